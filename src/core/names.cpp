// Name matching for user input: ASCII case folding and the optimal-string-alignment distance
// (restricted Damerau–Levenshtein; Damerau 1964, Levenshtein 1966), computed with three rows of
// the dynamic programme. Names are short, and a word much longer or shorter than a name is
// rejected by its length alone, so a hostile argument costs nothing.
#include "scribble/names.hpp"

#include <algorithm>
#include <vector>

namespace scribble {
namespace {

char fold(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// The largest distance at which `word` still gets a suggestion.
std::size_t max_distance(std::string_view word) {
  return std::max<std::size_t>(1, word.size() / 3);
}

}  // namespace

bool same_name(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [](char x, char y) { return fold(x) == fold(y); });
}

std::size_t name_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  // prev2, prev, cur [j]: the distance from the first i - 2, i - 1, i characters of a to the
  // first j of b.
  std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const bool same = fold(a[i - 1]) == fold(b[j - 1]);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
      if (i > 1 && j > 1 && fold(a[i - 1]) == fold(b[j - 2]) && fold(a[i - 2]) == fold(b[j - 1])) {
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
      }
    }
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

std::optional<std::string_view> closest_name(std::string_view word,
                                             std::span<const std::string_view> names) {
  if (word.empty()) return std::nullopt;
  const std::size_t limit = max_distance(word);
  std::optional<std::string_view> best;
  std::size_t best_distance = limit + 1;
  for (const std::string_view name : names) {
    // The distance is at least the difference in length.
    const std::size_t gap =
        name.size() > word.size() ? name.size() - word.size() : word.size() - name.size();
    if (gap >= best_distance) continue;
    const std::size_t d = name_distance(word, name);
    if (d < best_distance) {
      best = name;
      best_distance = d;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, std::span<const std::string_view> names) {
  const std::optional<std::string_view> name = closest_name(word, names);
  if (!name) return "";
  return "did you mean '" + std::string(*name) + "'?";
}

}  // namespace scribble
