// The separation's must-shows on synthetic patches: white uses no ink, a tint of one pen is
// drawn by that pen, greys go to black when there is one and to balanced CMY when not; colours
// the pens can make are matched; coverage is smooth along a ramp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scribble/colour.hpp"
#include "scribble/error.hpp"

namespace scribble {
namespace {

// A flat image of one sRGB colour.
Image flat_colour(const Rgb& c, int w = 8, int h = 8) {
  Image img;
  img.width = w;
  img.height = h;
  img.grey.assign(static_cast<std::size_t>(w) * h, static_cast<float>(c.g));
  img.rgb.resize(3 * img.grey.size());
  for (std::size_t i = 0; i < img.grey.size(); ++i) {
    img.rgb[3 * i] = static_cast<float>(c.r);
    img.rgb[3 * i + 1] = static_cast<float>(c.g);
    img.rgb[3 * i + 2] = static_cast<float>(c.b);
  }
  return img;
}

// The sRGB colour the multiply model gives for coverages `c`.
Rgb model_colour(const std::vector<Pen>& pens, const std::vector<double>& c) {
  const auto r = multiply_reflectance(pens, c);
  return {linear_to_srgb(r[0]), linear_to_srgb(r[1]), linear_to_srgb(r[2])};
}

std::vector<double> coverage_of(const Image& img, const std::vector<Pen>& pens) {
  const Separation s = separate(img, pens);
  std::vector<double> c;
  for (const DensityMap& m : s.coverage) {
    c.push_back(m.total() / static_cast<double>(m.values().size()));
  }
  return c;
}

Lab lab_of(const Rgb& c) {
  return lab_from_linear({srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)});
}

TEST(Separate, WhiteUsesNoInk) {
  for (const char* set : {"cmyk", "cmy", "red,blue"}) {
    SCOPED_TRACE(set);
    for (double c : coverage_of(flat_colour({1, 1, 1}), parse_pens(set))) EXPECT_LT(c, 1e-3);
  }
}

TEST(Separate, AFlatTintOfOnePenIsDrawnByThatPen) {
  const std::vector<Pen> pens = parse_pens("cmyk");
  for (std::size_t k = 0; k < pens.size(); ++k) {
    for (double tint : {0.3, 0.6}) {
      SCOPED_TRACE(pens[k].name + " " + std::to_string(tint));
      std::vector<double> want(pens.size(), 0.0);
      want[k] = tint;
      const std::vector<double> got = coverage_of(flat_colour(model_colour(pens, want)), pens);
      double others = 0.0;
      for (std::size_t j = 0; j < pens.size(); ++j) others += j == k ? 0.0 : got[j];
      EXPECT_NEAR(got[k], tint, 0.08);
      EXPECT_LT(others, 0.1 * got[k]);
    }
  }
}

TEST(Separate, GreysGoToBlackWithABlackPenAndToBalancedCmyWithout) {
  for (double v : {0.25, 0.5, 0.75}) {
    SCOPED_TRACE(v);
    const Image grey = flat_colour({v, v, v});
    const std::vector<double> cmyk = coverage_of(grey, parse_pens("cmyk"));
    const double cmy_ink = cmyk[0] + cmyk[1] + cmyk[2];
    EXPECT_GT(cmyk[3], 2.0 * cmy_ink) << cmyk[0] << " " << cmyk[1] << " " << cmyk[2];
    const std::vector<double> cmy = coverage_of(grey, parse_pens("cmy"));
    const auto [lo, hi] = std::minmax_element(cmy.begin(), cmy.end());
    // All three pens share a grey; cyan does most (this cyan absorbs less of its own light).
    EXPECT_GT(*lo, 0.1);
    EXPECT_GT(*lo, 0.4 * *hi) << cmy[0] << " " << cmy[1] << " " << cmy[2];
  }
}

TEST(Separate, ColoursThePensCanMakeAreMatched) {
  const std::vector<Pen> pens = parse_pens("cmyk");
  const std::vector<std::vector<double>> mixes = {
      {0.2, 0.7, 0.1, 0.0}, {0.6, 0.0, 0.6, 0.1}, {0.1, 0.3, 0.8, 0.0}, {0.5, 0.5, 0.0, 0.2}};
  for (const auto& mix : mixes) {
    const Rgb colour = model_colour(pens, mix);
    const std::vector<double> got = coverage_of(flat_colour(colour), pens);
    EXPECT_LT(delta_e76(lab_of(model_colour(pens, got)), lab_of(colour)), 2.0);
  }
}

TEST(Separate, CoverageIsSmoothAlongAColourRamp) {
  // Orange to teal through grey: every pen's coverage changes little from pixel to pixel.
  const int w = 256;
  Image img = flat_colour({0, 0, 0}, w, 2);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < w; ++x) {
      const double t = x / (w - 1.0);
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      img.rgb[3 * i] = static_cast<float>(1.0 - 0.9 * t);
      img.rgb[3 * i + 1] = static_cast<float>(0.5 + 0.1 * t);
      img.rgb[3 * i + 2] = static_cast<float>(0.1 + 0.6 * t);
    }
  }
  const Separation s = separate(img, parse_pens("cmyk"));
  for (const DensityMap& m : s.coverage) {
    double jump = 0.0;
    for (int x = 1; x < w; ++x) jump = std::max(jump, std::abs(m.at(x, 0) - m.at(x - 1, 0)));
    EXPECT_LT(jump, 0.05);
  }
}

TEST(Separate, GreyImagesAreNeutralAndOptionsAreChecked) {
  Image grey;
  grey.width = grey.height = 4;
  grey.grey.assign(16, 0.5f);
  const std::vector<double> c = coverage_of(grey, parse_pens("cmyk"));
  EXPECT_GT(c[3], 0.3);
  SeparationOptions bad;
  bad.grid = 2;
  EXPECT_THROW(separate(grey, parse_pens("cmyk"), bad), OptionError);
  bad = {};
  bad.ink_weight = -1.0;
  EXPECT_THROW(separate(grey, parse_pens("cmyk"), bad), OptionError);
  EXPECT_THROW(separate(grey, {}, {}), OptionError);
}

}  // namespace
}  // namespace scribble
