// Name matching: the distance, the suggestion threshold, case, and the style parser that uses
// them.
#include "scribble/names.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>

#include "scribble/error.hpp"
#include "scribble/style.hpp"

namespace scribble {
namespace {

constexpr std::array<std::string_view, 5> kNames{"voronoi", "render", "stipple", "tsp", "mst"};

TEST(NamesTest, DistanceCountsEachEdit) {
  EXPECT_EQ(name_distance("voronoi", "voronoi"), 0u);
  EXPECT_EQ(name_distance("voronio", "voronoi"), 1u);  // adjacent swap
  EXPECT_EQ(name_distance("rendr", "render"), 1u);     // insert
  EXPECT_EQ(name_distance("renderr", "render"), 1u);   // delete
  EXPECT_EQ(name_distance("rendor", "render"), 1u);    // substitute
  EXPECT_EQ(name_distance("", "tsp"), 3u);
  EXPECT_EQ(name_distance("tsp", ""), 3u);
  EXPECT_EQ(name_distance("ca", "abc"), 3u);  // optimal string alignment: no edit inside a swap
  EXPECT_EQ(name_distance("kitten", "sitting"), 3u);
}

TEST(NamesTest, DistanceAndEqualityIgnoreCase) {
  EXPECT_EQ(name_distance("VORONOI", "voronoi"), 0u);
  EXPECT_EQ(name_distance("VoRoNio", "voronoi"), 1u);
  EXPECT_TRUE(same_name("Voronoi", "voronoi"));
  EXPECT_TRUE(same_name("rd-LOOP", "rd-loop"));
  EXPECT_FALSE(same_name("voronoi", "voronoi "));
  EXPECT_FALSE(same_name("tsp", "mst"));
}

TEST(NamesTest, SuggestsTheClosestNearName) {
  EXPECT_EQ(closest_name("voronio", kNames), "voronoi");
  EXPECT_EQ(closest_name("rendr", kNames), "render");
  EXPECT_EQ(closest_name("stippple", kNames), "stipple");
  EXPECT_EQ(closest_name("STIPLE", kNames), "stipple");
  EXPECT_EQ(closest_name("Render", kNames), "render");  // a case-only difference
  EXPECT_EQ(closest_name("ts", kNames), "tsp");         // short words allow one edit
  EXPECT_EQ(closest_name("mts", kNames), "mst");
  // Two names one edit away: the first one listed.
  EXPECT_EQ(closest_name("tst", kNames), "tsp");
}

TEST(NamesTest, NoSuggestionForFarWords) {
  EXPECT_EQ(closest_name("sketchy", kNames), std::nullopt);
  EXPECT_EQ(closest_name("", kNames), std::nullopt);
  EXPECT_EQ(closest_name("x", kNames), std::nullopt);
  EXPECT_EQ(closest_name("rndr", kNames), std::nullopt);  // 2 edits in 4 letters is too many
  EXPECT_EQ(closest_name("voronoi", std::span<const std::string_view>{}), std::nullopt);
  EXPECT_EQ(closest_name(std::string(100000, 'v'), kNames), std::nullopt);
}

TEST(NamesTest, DidYouMeanText) {
  EXPECT_EQ(did_you_mean("voronio", kNames), "did you mean 'voronoi'?");
  EXPECT_EQ(did_you_mean("sketchy", kNames), "");
}

TEST(NamesTest, ParseStyleIgnoresCase) {
  EXPECT_EQ(parse_style("voronoi"), Style::kVoronoi);
  EXPECT_EQ(parse_style("Voronoi"), Style::kVoronoi);
  EXPECT_EQ(parse_style("VORONOI"), Style::kVoronoi);
  EXPECT_EQ(parse_style("Rd-Loop-Round"), Style::kRdLoopRound);
  for (const StyleInfo& s : styles()) EXPECT_EQ(parse_style(s.name), s.style) << s.name;
}

std::string style_error(std::string_view name) {
  try {
    parse_style(name);
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "style");
    return e.reason();
  }
  ADD_FAILURE() << "no error for " << name;
  return "";
}

TEST(NamesTest, ParseStyleSuggestsTheClosestStyle) {
  const std::string near = style_error("voronio");
  EXPECT_NE(near.find("unknown style 'voronio'"), std::string::npos) << near;
  EXPECT_NE(near.find("did you mean 'voronoi'?"), std::string::npos) << near;
  EXPECT_NE(near.find(style_list()), std::string::npos) << near;
  EXPECT_NE(style_error("rd-loop-rund").find("did you mean 'rd-loop-round'?"), std::string::npos);
  const std::string far = style_error("sketchy");
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_NE(far.find(style_list()), std::string::npos) << far;
}

}  // namespace
}  // namespace scribble
