// Tone calibration in render(): passes must bring the blurred rendering closer to the photo
// (lower MAE, gamma nearer 1) without breaking equal ink or determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "scribble/error.hpp"
#include "scribble/evaluate.hpp"
#include "scribble/pipeline.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

struct Measured {
  double mae = 0.0;    // at sigma = 2h, the figure calibration minimises
  double gamma = 0.0;  // at sigma = h
  double ink = 0.0;
};

Measured measure(const RenderResult& r, const Image& image) {
  EvalOptions eo;
  eo.point_count = r.count;
  eo.spacing_factors = {1.0, 2.0};
  const ToneReport t = evaluate(r.drawing, darkness(image), eo);
  return {t.per_sigma[1].mae, t.per_sigma[0].gamma, t.ink_ratio};
}

RenderOptions options(Style style, int calibrate) {
  RenderOptions o;
  o.connect.style = style;
  o.stipple.count = 1200;
  o.calibration.passes = calibrate;
  o.stipple.max_iterations = 10;
  return o;
}

TEST(Calibrate, StraightensTheToneOfADenseNetOnARamp) {
  const Image ramp = test::ramp_image(192, 192, 0.05, 1.0);
  const Measured raw = measure(render(ramp, options(Style::kDelaunay, 0)), ramp);
  const Measured cal = measure(render(ramp, options(Style::kDelaunay, 2)), ramp);
  RecordProperty("gamma_raw", std::to_string(raw.gamma));
  RecordProperty("gamma_calibrated", std::to_string(cal.gamma));
  // Uncalibrated, a Delaunay net is too light in the darks (its lines overlap there).
  EXPECT_LT(raw.gamma, 0.9);
  EXPECT_LT(cal.mae, 0.75 * raw.mae);
  EXPECT_NEAR(cal.gamma, 1.0, 0.06);
  EXPECT_NEAR(cal.ink, 1.0, 0.01);  // the total is still the photo's
}

TEST(Calibrate, HelpsOnAPhotoAndNeverReturnsAWorseRender) {
  const Image photo = sample_image();
  for (Style style : {Style::kVoronoi, Style::kRdEdges}) {
    const Measured raw = measure(render(photo, options(style, 0)), photo);
    const Measured cal = measure(render(photo, options(style, 1)), photo);
    EXPECT_LT(cal.mae, 0.9 * raw.mae) << style_name(style);
    EXPECT_NEAR(cal.ink, 1.0, 0.01) << style_name(style);
  }
}

TEST(Calibrate, IsDeterministic) {
  const Image ramp = test::ramp_image(128, 96, 0.1, 0.9);
  RenderOptions o = options(Style::kCubes, 1);
  o.stipple.count = 500;
  const RenderResult a = render(ramp, o), b = render(ramp, o);
  ASSERT_EQ(a.drawing.lines.size(), b.drawing.lines.size());
  for (std::size_t i = 0; i < a.drawing.lines.size(); ++i) {
    ASSERT_EQ(a.drawing.lines[i].points.size(), b.drawing.lines[i].points.size());
    for (std::size_t k = 0; k < a.drawing.lines[i].points.size(); ++k) {
      EXPECT_EQ(a.drawing.lines[i].points[k].x, b.drawing.lines[i].points[k].x);
      EXPECT_EQ(a.drawing.lines[i].points[k].y, b.drawing.lines[i].points[k].y);
    }
  }
  EXPECT_EQ(a.drawing.line_width, b.drawing.line_width);
}

TEST(Calibrate, RejectsOutOfRangePassCounts) {
  const Image ramp = test::ramp_image(32, 32);
  EXPECT_THROW(render(ramp, options(Style::kTsp, -1)), Error);
  EXPECT_THROW(render(ramp, options(Style::kTsp, 11)), Error);
}

}  // namespace
}  // namespace scribble
