// Test charts: known darkness everywhere.
#include "scribble/chart.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scribble/error.hpp"

namespace scribble {
namespace {

TEST(Chart, RampRisesLinearlyLeftToRight) {
  const Image ramp = make_chart(ChartKind::kRamp, 100, 7);
  ASSERT_EQ(ramp.width, 100);
  ASSERT_EQ(ramp.height, 7);
  for (int y = 0; y < 7; ++y) {
    for (int x = 0; x < 100; ++x) EXPECT_NEAR(1.0 - ramp.at(x, y), (x + 0.5) / 100.0, 1e-6);
  }
}

TEST(Chart, PatchesHaveKnownDarknessOnWhite) {
  const int w = 240, h = 180;
  const std::vector<ChartPatch> patches = chart_patches(w, h);
  ASSERT_EQ(patches.size(), 16u);
  const Image chart = make_chart(ChartKind::kPatches, w, h);
  std::vector<int> owner(static_cast<std::size_t>(w) * h, -1);
  for (std::size_t k = 0; k < patches.size(); ++k) {
    const ChartPatch& p = patches[k];
    EXPECT_NEAR(p.darkness, 0.05 + 0.06 * static_cast<double>(k), 1e-12);
    EXPECT_GE(p.x0, 1);
    EXPECT_GE(p.y0, 1);
    EXPECT_LE(p.x1, w - 1);
    EXPECT_LE(p.y1, h - 1);
    EXPECT_GT(p.x1 - p.x0, 40);
    for (int y = p.y0; y < p.y1; ++y) {
      for (int x = p.x0; x < p.x1; ++x) {
        EXPECT_EQ(owner[static_cast<std::size_t>(y) * w + x], -1);  // patches do not overlap
        owner[static_cast<std::size_t>(y) * w + x] = static_cast<int>(k);
      }
    }
  }
  EXPECT_NEAR(patches.back().darkness, 0.95, 1e-12);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int k = owner[static_cast<std::size_t>(y) * w + x];
      const double d = 1.0 - chart.at(x, y);
      EXPECT_NEAR(d, k < 0 ? 0.0 : patches[static_cast<std::size_t>(k)].darkness, 1e-6);
    }
  }
}

TEST(Chart, RejectsBadKindsAndSizes) {
  EXPECT_EQ(parse_chart_kind("ramp"), ChartKind::kRamp);
  EXPECT_EQ(parse_chart_kind("patches"), ChartKind::kPatches);
  EXPECT_EQ(chart_kind_name(ChartKind::kPatches), "patches");
  EXPECT_THROW(parse_chart_kind("zebra"), Error);
  EXPECT_THROW(make_chart(ChartKind::kRamp, 0, 10), Error);
  EXPECT_THROW(make_chart(ChartKind::kRamp, 10, -1), Error);
  EXPECT_THROW(make_chart(ChartKind::kRamp, 40000, 10), Error);
  EXPECT_THROW(make_chart(ChartKind::kRamp, 30000, 30000), Error);
  EXPECT_THROW(make_chart(ChartKind::kPatches, 8, 100), Error);  // no room for 4 patches
  EXPECT_NO_THROW(make_chart(ChartKind::kPatches, 9, 9));
  EXPECT_NO_THROW(make_chart(ChartKind::kRamp, 1, 1));
}

}  // namespace
}  // namespace scribble
