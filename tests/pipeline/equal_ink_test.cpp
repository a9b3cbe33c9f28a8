// Equal ink (apply_equal_ink) and the pen-width solve in render(): the drawing's measured ink
// equals the target, fixed widths are only reported, and a given pen gets its point count.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "scribble/pipeline.hpp"
#include "scribble/raster.hpp"
#include "scribble/stipple.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

// A dense random polyline over a 200 x 150 frame: its strokes overlap, so the nominal width
// (ink / length) under-covers.
Drawing scribble_lines(unsigned seed, int vertices) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Drawing d;
  d.width = 200, d.height = 150;
  Polyline line;
  for (int i = 0; i < vertices; ++i) line.points.push_back({200 * u(rng), 150 * u(rng)});
  d.lines.push_back(line);
  return d;
}

Drawing dots(unsigned seed, int n) {
  Drawing d;
  d.width = 200, d.height = 150;
  d.dots = test::random_points(n, seed, 200.0, 150.0);
  d.lines.clear();
  return d;
}

double coverage(const Drawing& d) { return rasterize(d).total(); }

TEST(EqualInk, CompensatedLinesAndDotsCarryTheTargetInk) {
  for (unsigned seed : {1u, 2u, 3u}) {
    for (Drawing d : {scribble_lines(seed, 300), dots(seed, 2000)}) {
      InkOptions o;
      o.target_ink = 0.3 * d.width * d.height;
      const InkReport r = apply_equal_ink(d, o);
      const bool is_dots = d.lines.empty();
      EXPECT_NEAR(r.measured_ratio, 1.0, 2e-3) << (is_dots ? "dots" : "lines");
      EXPECT_NEAR(coverage(d) / o.target_ink, 1.0, 2e-3);
      EXPECT_DOUBLE_EQ(is_dots ? d.dot_diameter : d.line_width, r.width);
      // Overlaps only ever take ink away, so the width that meets the target is wider.
      EXPECT_GT(r.width, r.nominal_width);
      EXPECT_LT(r.nominal_ratio, 1.0);
      if (is_dots) {
        EXPECT_DOUBLE_EQ(r.nominal_width, dot_diameter_for_count(o.target_ink, 2000.0));
      } else {
        EXPECT_NEAR(r.nominal_width, o.target_ink / total_length(d), 1e-12);
      }
    }
  }
}

TEST(EqualInk, WithoutCompensationTheNominalWidthIsKept) {
  Drawing d = scribble_lines(4, 300);
  InkOptions o;
  o.target_ink = 0.2 * d.width * d.height;
  o.compensate = false;
  const InkReport r = apply_equal_ink(d, o);
  EXPECT_DOUBLE_EQ(r.width, r.nominal_width);
  EXPECT_DOUBLE_EQ(d.line_width, r.nominal_width);
  EXPECT_NEAR(r.measured_ratio, coverage(d) / o.target_ink, 1e-9);
}

TEST(EqualInk, AFixedWidthIsOnlyMeasured) {
  Drawing d = scribble_lines(5, 300);
  InkOptions o;
  o.target_ink = 0.2 * d.width * d.height;
  o.fixed_width = 1.5;
  const InkReport r = apply_equal_ink(d, o);
  EXPECT_DOUBLE_EQ(r.width, 1.5);
  EXPECT_DOUBLE_EQ(d.line_width, 1.5);
  d.line_width = 1.5;
  EXPECT_NEAR(r.measured_ratio, coverage(d) / o.target_ink, 1e-9);
}

// A target the drawing cannot reach without covering everything: the bracketing stops (64x
// the nominal width) and the result is the closest it found, never past the frame's area.
TEST(EqualInk, UnreachableTargetsStopAtTheClosestWidth) {
  Drawing d = scribble_lines(6, 20);
  InkOptions o;
  o.target_ink = 2.0 * d.width * d.height;  // more ink than the frame holds
  const InkReport r = apply_equal_ink(d, o);
  EXPECT_GT(r.width, r.nominal_width);
  EXPECT_LE(r.measured_ratio, 0.5 + 1e-9);  // coverage <= the frame's area
  Drawing empty;
  empty.width = empty.height = 10;
  EXPECT_EQ(apply_equal_ink(empty, o).width, 0.0);  // nothing to widen: unchanged
}

// A pen given (1.2 px at the default 0.25 mm per pixel): render solves the point count so the
// measured ink is the image's.
TEST(PenSolve, ConvergesWithinTwoPercent) {
  const Image image = test::ramp_image(160, 120, 0.1, 0.9);
  for (Style style : {Style::kDelaunay, Style::kStipples, Style::kRdEdges}) {
    RenderOptions o;
    o.connect.style = style;
    o.stipple.count = 300;  // a poor first guess on purpose
    o.plot.pen_width_mm = 0.3;
    o.calibration.passes = 0;
    o.stipple.max_iterations = 5;
    const RenderResult r = render(image, o);
    SCOPED_TRACE(std::string(style_name(style)));
    EXPECT_NEAR(r.ink.measured_ratio, 1.0, 0.02);
    EXPECT_NEAR(r.ink.width, 1.2, 1e-12);  // the pen is not widened: n is solved instead
    const Drawing& out = r.plot.drawing;   // as written: the pen's width in millimetres
    EXPECT_NEAR((out.lines.empty() ? out.dot_diameter : out.line_width) * r.plot.mm_per_unit, 0.3,
                1e-12);
    EXPECT_NE(r.count, 300);
  }
}

}  // namespace
}  // namespace scribble
