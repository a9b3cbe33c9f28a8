// Colour science and pens: sRGB and CIELAB against known values, CIEDE2000 against Sharma et
// al.'s test pairs, and the pen parsers' accepted and refused inputs.
#include "scribble/colour.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scribble/error.hpp"

namespace scribble {
namespace {

TEST(ColourSpace, SrgbRoundTripsAndHitsKnownValues) {
  for (double v = 0.0; v <= 1.0; v += 0.05)
    EXPECT_NEAR(linear_to_srgb(srgb_to_linear(v)), v, 1e-12);
  EXPECT_NEAR(srgb_to_linear(128.0 / 255.0), 0.2158, 1e-4);  // sRGB 128 reflects ~22 %
  EXPECT_NEAR(linear_to_srgb(0.5), 188.0 / 255.0, 0.5 / 255.0);
}

TEST(ColourSpace, LabOfWhiteBlackAndGreys) {
  const Lab white = lab_from_linear({1.0, 1.0, 1.0});
  EXPECT_NEAR(white.l, 100.0, 1e-3);
  EXPECT_NEAR(white.a, 0.0, 1e-3);
  EXPECT_NEAR(white.b, 0.0, 1e-3);
  EXPECT_NEAR(lab_from_linear({0.0, 0.0, 0.0}).l, 0.0, 1e-9);
  const Lab grey = lab_from_linear({0.18, 0.18, 0.18});
  EXPECT_NEAR(grey.l, 49.5, 0.1);  // middle grey
  EXPECT_NEAR(grey.a, 0.0, 1e-3);
  // sRGB red: L 53.24, a 80.09, b 67.20 (the usual published figures).
  const Lab red = lab_from_linear({1.0, 0.0, 0.0});
  EXPECT_NEAR(red.l, 53.24, 0.05);
  EXPECT_NEAR(red.a, 80.09, 0.1);
  EXPECT_NEAR(red.b, 67.20, 0.1);
}

TEST(ColourSpace, Ciede2000MatchesSharmasTestData) {
  struct Pair {
    Lab x, y;
    double de;
  };
  const Pair pairs[] = {
      {{50.0, 2.6772, -79.7751}, {50.0, 0.0, -82.7485}, 2.0425},
      {{50.0, 3.1571, -77.2803}, {50.0, 0.0, -82.7485}, 2.8615},
      {{50.0, 0.0, 0.0}, {50.0, -1.0, 2.0}, 2.3669},
      {{50.0, 2.49, -0.001}, {50.0, -2.49, 0.0011}, 7.2195},
      {{50.0, 2.5, 0.0}, {73.0, 25.0, -18.0}, 27.1492},
      {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
      {{22.7233, 20.0904, -46.694}, {23.0331, 14.973, -42.5619}, 2.0373},
      {{2.0776, 0.0795, -1.135}, {0.9033, -0.0636, -0.5514}, 0.9082},
  };
  for (const Pair& p : pairs) {
    EXPECT_NEAR(delta_e2000(p.x, p.y), p.de, 1e-4);
    EXPECT_NEAR(delta_e2000(p.y, p.x), p.de, 1e-4);
  }
  EXPECT_NEAR(delta_e76({50, 0, 0}, {53, 4, 0}), 5.0, 1e-12);
}

TEST(Pens, SetsListsAndNames) {
  const std::vector<Pen> cmyk = parse_pens("CMYK");
  ASSERT_EQ(cmyk.size(), 4u);
  EXPECT_EQ(cmyk[0].name, "cyan");
  EXPECT_EQ(cmyk[3].name, "black");
  EXPECT_NEAR(cmyk[0].colour.g, 0xa0 / 255.0, 1e-12);
  const std::vector<Pen> list = parse_pens("#00a0e0, red ,#f0f");
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].name, "#00a0e0");
  EXPECT_EQ(list[1].name, "red");
  EXPECT_NEAR(list[2].colour.r, 1.0, 1e-12);
  EXPECT_NEAR(list[2].colour.g, 0.0, 1e-12);
  EXPECT_EQ(parse_pens("cmy").size(), 3u);
  EXPECT_EQ(hex_colour({1.0, 0.5, 0.0}), "#ff8000");
  EXPECT_EQ(hex_colour({2.0, -1.0, 0.2}), "#ff0033");
}

TEST(Pens, RefusesWhatIsNotAPenSet) {
  for (const char* bad :
       {"", "chartreuse", "#12345", "#ggg000", "cyan,,black", "white", "#ffffff", "cyan,#00a0e0",
        "red,green,blue,cyan,magenta,yellow,black,"
        "orange,brown"}) {
    SCOPED_TRACE(bad);
    try {
      parse_pens(bad);
      ADD_FAILURE() << "accepted";
    } catch (const OptionError& e) {
      EXPECT_EQ(e.field(), "pens");
    }
  }
}

TEST(Pens, PenFileGivesNamesColoursAndWidths) {
  const std::vector<Pen> pens =
      parse_pen_file("# my fineliners\nteal #008080 0.3\n\n  pink pink\n", "pens.txt");
  ASSERT_EQ(pens.size(), 2u);
  EXPECT_EQ(pens[0].name, "teal");
  EXPECT_NEAR(pens[0].width_mm, 0.3, 1e-12);
  EXPECT_EQ(pens[1].name, "pink");
  EXPECT_EQ(pens[1].width_mm, 0.0);
  try {
    parse_pen_file("teal #008080\nbad\n", "pens.txt");
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "pens.txt");
    EXPECT_NE(e.reason().find("line 2"), std::string::npos);
  }
  EXPECT_THROW(parse_pen_file("a #008080 -1\n", "p"), Error);
  EXPECT_THROW(parse_pen_file("a #008080 0.3 extra\n", "p"), Error);
  EXPECT_THROW(parse_pen_file("# nothing\n", "p"), Error);
}

TEST(Pens, MultiplyModelOfFullAndNoCoverage) {
  const std::vector<Pen> pens = parse_pens("cyan,yellow");
  const auto none = multiply_reflectance(pens, {0.0, 0.0});
  for (double v : none) EXPECT_DOUBLE_EQ(v, 1.0);
  const auto cyan = multiply_reflectance(pens, {1.0, 0.0});
  EXPECT_NEAR(cyan[1], srgb_to_linear(0xa0 / 255.0), 1e-12);
  // Cyan over yellow is green: little red and blue left, green kept.
  const auto both = multiply_reflectance(pens, {1.0, 1.0});
  EXPECT_LT(both[0], 0.01);
  EXPECT_LT(both[2], 0.02);
  EXPECT_GT(both[1], 0.25);  // 0.353 x the yellow's 0.79
}

}  // namespace
}  // namespace scribble
