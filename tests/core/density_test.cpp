// DensityMap integrals are exact for the pixel-constant density, at fractional bounds.
#include "scribble/density.hpp"

#include <gtest/gtest.h>

#include <random>

#include "scribble/error.hpp"

namespace scribble {
namespace {

DensityMap random_map(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> v(static_cast<std::size_t>(w) * h);
  for (double& x : v) x = u(rng);
  return DensityMap(w, h, v);
}

// Brute force: integrate by fine sampling of each pixel's overlap with [a, b) exactly.
double overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

TEST(DensityTest, RowMassAndMomentMatchBruteForce) {
  const DensityMap m = random_map(7, 3, 1);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 8.0);
  for (int trial = 0; trial < 200; ++trial) {
    double a = u(rng), b = u(rng);
    if (a > b) std::swap(a, b);
    const int y = trial % 3;
    double mass = 0.0, moment = 0.0;
    for (int x = 0; x < 7; ++x) {
      const double lo = std::max(a, double(x)), hi = std::min(b, x + 1.0);
      if (hi <= lo) continue;
      mass += m.at(x, y) * (hi - lo);
      moment += m.at(x, y) * (hi * hi - lo * lo) / 2.0;
    }
    EXPECT_NEAR(m.row_mass(y, a, b), mass, 1e-12);
    EXPECT_NEAR(m.row_moment_x(y, a, b), moment, 1e-12);
  }
}

TEST(DensityTest, RectMassMatchesBruteForce) {
  const DensityMap m = random_map(6, 5, 3);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.5, 7.0);
  for (int trial = 0; trial < 200; ++trial) {
    double x0 = u(rng), x1 = u(rng), y0 = u(rng), y1 = u(rng);
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    double want = 0.0;
    for (int y = 0; y < 5; ++y) {
      for (int x = 0; x < 6; ++x) {
        want += m.at(x, y) * overlap(x, x + 1.0, x0, x1) * overlap(y, y + 1.0, y0, y1);
      }
    }
    EXPECT_NEAR(m.rect_mass(x0, y0, x1, y1), want, 1e-12);
  }
  EXPECT_NEAR(m.rect_mass(0, 0, 6, 5), m.total(), 1e-12);
}

TEST(DensityTest, RejectsBadValues) {
  EXPECT_THROW(DensityMap(2, 2, {1, 2, 3}), Error);
  EXPECT_THROW(DensityMap(1, 1, {-1.0}), Error);
  EXPECT_THROW(DensityMap(1, 1, {std::nan("")}), Error);
  EXPECT_THROW(DensityMap(0, 1, {}), Error);
}

TEST(DensityTest, PixelDarknessIsOneMinusGrey) {
  Image img;
  img.width = 2;
  img.height = 1;
  img.grey = {0.25f, 1.0f};
  const DensityMap d = darkness(img, ToneSpace::kPixel);
  EXPECT_NEAR(d.at(0, 0), 0.75, 1e-6);
  EXPECT_NEAR(d.at(1, 0), 0.0, 1e-6);
  EXPECT_NEAR(d.total(), 0.75, 1e-6);
}

TEST(Darkness, ToneSpacesPixelAndLinear) {
  Image img;
  img.width = 3;
  img.height = 1;
  img.grey = {0.0f, 128.0f / 255.0f, 1.0f};
  const DensityMap pixel = darkness(img, ToneSpace::kPixel);
  const DensityMap linear = darkness(img, ToneSpace::kLinear);
  EXPECT_EQ(kDefaultToneSpace, ToneSpace::kLinear);  // chosen by measurement, docs/colour.md
  for (const ToneSpace space : {ToneSpace::kPixel, ToneSpace::kLinear}) {
    EXPECT_EQ(parse_tone_space(tone_space_name(space)), space);
    for (double v : {0.0, 0.02, 0.3, 0.5, 0.97, 1.0}) {
      Image one;
      one.width = one.height = 1;
      one.grey = {static_cast<float>(v)};
      EXPECT_NEAR(grey_of_darkness(darkness(one, space).at(0, 0), space), v, 1e-6);
    }
  }
  EXPECT_NEAR(pixel.at(1, 0), 1.0 - 128.0 / 255.0, 1e-6);
  EXPECT_NEAR(linear.at(1, 0), 1.0 - 0.2158, 1e-4);  // sRGB 128 reflects 21.6 % of the light
  for (const DensityMap* d : {&pixel, &linear}) {
    EXPECT_NEAR(d->at(0, 0), 1.0, 1e-12);
    EXPECT_NEAR(d->at(2, 0), 0.0, 1e-12);
  }
  EXPECT_EQ(parse_tone_space("Linear"), ToneSpace::kLinear);
  EXPECT_EQ(parse_tone_space("pixel"), ToneSpace::kPixel);
  try {
    parse_tone_space("lenear");
    ADD_FAILURE() << "accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "tone_space");
    EXPECT_NE(e.reason().find("did you mean 'linear'"), std::string::npos) << e.reason();
  }
}

}  // namespace
}  // namespace scribble
