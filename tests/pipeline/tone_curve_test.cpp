// The global tone correction of render()'s calibration: the monotone fit of a measured tone
// curve and its inversion.
#include "pipeline/tone_curve.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace scribble::detail {
namespace {

ToneBin bin(double target, double rendered, std::size_t count) {
  ToneBin b;
  b.target_mean = target;
  b.rendered_mean = rendered;
  b.count = count;
  return b;
}

// 16 bins from 0.03 to 0.97 rendered as `law` gives, 1000 pixels each.
template <class Law>
std::vector<ToneBin> curve(Law law) {
  std::vector<ToneBin> bins;
  for (int k = 0; k < 16; ++k) {
    const double t = (k + 0.5) / 16.0;
    bins.push_back(bin(t, law(t), 1000));
  }
  return bins;
}

TEST(ToneCurve, AMonotoneCurveIsItsOwnFit) {
  const std::vector<ToneBin> bins = curve([](double t) { return t * t; });
  const std::vector<double> fit = monotone_fit(bins);
  ASSERT_EQ(fit.size(), bins.size());
  for (std::size_t k = 0; k < bins.size(); ++k) EXPECT_DOUBLE_EQ(fit[k], bins[k].rendered_mean);
}

// A few bright pixels amid dark ones render dark (lines bridge them): pooled by weight with
// the large bin after them, not raising it.
TEST(ToneCurve, ASmallViolatingBinIsPooledByWeight) {
  const std::vector<ToneBin> bins{bin(0.1, 0.5, 20), bin(0.2, 0.15, 10000), bin(0.3, 0.3, 10000)};
  const std::vector<double> fit = monotone_fit(bins);
  const double pooled = (20 * 0.5 + 10000 * 0.15) / 10020.0;
  EXPECT_NEAR(fit[0], pooled, 1e-12);
  EXPECT_NEAR(fit[1], pooled, 1e-12);
  EXPECT_NEAR(fit[2], 0.3, 1e-12);
  for (std::size_t k = 1; k < fit.size(); ++k) EXPECT_GE(fit[k], fit[k - 1]);
}

TEST(ToneCurve, AFaithfulRenderLeavesTheCorrectionAlone) {
  const Lut g = update_lut(identity_lut(), curve([](double t) { return t; }));
  for (double d = 0.0; d <= 1.0; d += 0.05) EXPECT_NEAR(lookup(g, d), d, 1e-3) << d;
}

TEST(ToneCurve, ARenderTooLightGetsMoreDarknessAndStaysMonotone) {
  const Lut g = update_lut(identity_lut(), curve([](double t) { return 0.8 * t; }));
  EXPECT_NEAR(lookup(g, 0.4), 0.5, 1e-3);  // 0.5 rendered as 0.4
  for (int i = 1; i < kLutSize; ++i) ASSERT_GE(g[i], g[i - 1]);
  EXPECT_LE(g.back(), kLutMax);
  EXPECT_GT(g.back(), 1.0);  // the darkest tones ask for more than darkness 1 gave
}

// The camera's highlights amid its dark coat, with a thick pen: the lightest bin, small,
// renders dark. The light tones must keep about their darkness (a running maximum gave them
// a fifth of it).
TEST(ToneCurve, ASmallDarkLightBinDoesNotStarveTheLightTones) {
  std::vector<ToneBin> bins = curve([](double t) { return t; });
  bins[0] = bin(bins[0].target_mean, 0.5, 20);
  const Lut g = update_lut(identity_lut(), bins);
  for (double d : {0.2, 0.3, 0.4}) EXPECT_NEAR(lookup(g, d), d, 0.03) << d;
}

}  // namespace
}  // namespace scribble::detail
