// Names a user types (styles, methods, commands, options): matched without regard to ASCII case,
// and a near miss answered with the closest known name ("did you mean 'voronoi'?").
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace scribble {

// True when `a` and `b` are equal ignoring ASCII case ("Voronoi" == "voronoi").
bool same_name(std::string_view a, std::string_view b);

// The optimal-string-alignment distance between `a` and `b` ignoring ASCII case: the fewest
// insertions, deletions, substitutions and swaps of two adjacent characters that turn one into
// the other (Damerau–Levenshtein without edits inside a swapped pair). Cost O(|a| |b|).
std::size_t name_distance(std::string_view a, std::string_view b);

// The name in `names` closest to `word` by name_distance, when that distance is at most
// max(1, |word| / 3); the first such name on a tie. nullopt when none is that close (or `word`
// is empty). A `word` equal to a name but for case gets that name back.
std::optional<std::string_view> closest_name(std::string_view word,
                                             std::span<const std::string_view> names);

// "did you mean 'NAME'?" for closest_name(word, names), or "" when there is none.
std::string did_you_mean(std::string_view word, std::span<const std::string_view> names);

}  // namespace scribble
