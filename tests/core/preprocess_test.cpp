// The paper's pre-processing: mapping properties, contrast bound, and error diffusion
// preserving block means where rounding does not.
#include "scribble/preprocess.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scribble/error.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

TEST(ToneTest, MappingIsMonotoneAndEndsAtOne) {
  for (double k : {1.0, 3.0, 8.0, static_cast<double>(INFINITY)}) {
    for (double e : {0.5, 1.0, 2.0, 3.0}) {
      PreprocessOptions o{k, e};
      double prev = -1.0;
      for (int i = 0; i <= 1000; ++i) {
        const double p = tone_map(i / 1000.0, o);
        EXPECT_GE(p, prev);
        prev = p;
      }
      EXPECT_NEAR(tone_map(1.0, o), 1.0, 1e-12);
    }
  }
}

TEST(ToneTest, ContrastBoundsDensityRatio) {
  for (double k : {1.5, 3.0, 8.0}) {
    for (double e : {1.0, 2.0}) {
      PreprocessOptions o{k, e};
      const double ratio = tone_map(1.0, o) / tone_map(0.0, o);
      EXPECT_NEAR(ratio, std::pow(k, e), 1e-9);
    }
  }
  PreprocessOptions plain{INFINITY, 2.0};
  EXPECT_EQ(tone_map(0.0, plain), 0.0);
  EXPECT_NEAR(tone_map(0.5, plain), 0.25, 1e-12);
}

TEST(ToneTest, ValidateRejectsBadValues) {
  EXPECT_THROW((PreprocessOptions{0.0, 2.0}.validate()), Error);
  EXPECT_THROW((PreprocessOptions{0.5, 2.0}.validate()), Error);
  EXPECT_THROW((PreprocessOptions{std::nan(""), 2.0}.validate()), Error);
  EXPECT_THROW((PreprocessOptions{8.0, -1.0}.validate()), Error);
  EXPECT_THROW((PreprocessOptions{8.0, 0.0}.validate()), Error);
  EXPECT_THROW((PreprocessOptions{8.0, INFINITY}.validate()), Error);
  EXPECT_NO_THROW((PreprocessOptions{1.0, 2.0}.validate()));
}

// Mean of 255 - grey over 16x16 blocks vs the float density, in grey levels.
double worst_block_error(const DensityMap& p, const std::vector<std::uint8_t>& grey) {
  double worst = 0.0;
  for (int by = 0; by + 16 <= p.height(); by += 16) {
    for (int bx = 0; bx + 16 <= p.width(); bx += 16) {
      double want = 0.0, got = 0.0;
      for (int y = by; y < by + 16; ++y) {
        for (int x = bx; x < bx + 16; ++x) {
          want += p.at(x, y) * 255.0;
          got += 255.0 - grey[static_cast<std::size_t>(y) * p.width() + x];
        }
      }
      worst = std::max(worst, std::abs(want - got) / 256.0);
    }
  }
  return worst;
}

TEST(ToneTest, ErrorDiffusionKeepsBlockMeansOnCamera) {
  const DensityMap d = darkness(sample_image());
  const DensityMap p = preprocess(d, PreprocessOptions{8.0, 2.0});
  EXPECT_LE(worst_block_error(p, quantize_grey8(p, true)), 1.0);
}

TEST(ToneTest, ErrorDiffusionBeatsRoundingOnLightRamp) {
  // Darkness 0..0.1: squared, at most 0.01 * 255 = 2.55 grey levels; rounding loses most.
  const DensityMap d = test::density_of(test::ramp_image(256, 64, 0.0, 0.1));
  const DensityMap p = preprocess(d, PreprocessOptions{INFINITY, 2.0});
  const double dithered = worst_block_error(p, quantize_grey8(p, true));
  const double rounded = worst_block_error(p, quantize_grey8(p, false));
  EXPECT_LE(dithered, 0.2);
  EXPECT_GE(rounded, 0.4);
  EXPECT_LT(dithered, rounded / 2.0);
}

TEST(ToneTest, PreprocessKeepsSizeAndSquares) {
  const DensityMap d = test::density_of(test::flat_image(5, 4, 0.5));
  const DensityMap p = preprocess(d, PreprocessOptions{});
  ASSERT_EQ(p.width(), 5);
  ASSERT_EQ(p.height(), 4);
  EXPECT_NEAR(p.at(2, 2), 0.25, 1e-6);
}

}  // namespace
}  // namespace scribble
