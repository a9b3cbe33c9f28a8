// RenderOptions composes the stages' options: each is checked by its own validate(), errors
// name the field, and render() resolves the cross-stage values (pen, page, pre-processing).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "scribble/error.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/tsp.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

TEST(RenderOptions, EveryStageIsValidatedNamingTheField) {
  struct Case {
    const char* field;
    std::function<void(RenderOptions&)> set;
  };
  const std::vector<Case> cases = {
      {"count", [](RenderOptions& o) { o.stipple.count = 0; }},
      {"max_iterations", [](RenderOptions& o) { o.stipple.max_iterations = -1; }},
      {"exponent", [](RenderOptions& o) { o.preprocessing.exponent = 0.0; }},
      {"time_limit", [](RenderOptions& o) { o.connect.tour.time_limit = -1.0; }},
      {"fixed_width", [](RenderOptions& o) { o.ink.fixed_width = NAN; }},
      {"supersample", [](RenderOptions& o) { o.ink.supersample = 0; }},
      {"pen_width_mm", [](RenderOptions& o) { o.plot.pen_width_mm = -0.3; }},
      {"width_mm", [](RenderOptions& o) { o.plot.width_mm = INFINITY; }},
      {"passes", [](RenderOptions& o) { o.calibration.passes = 11; }},
      {"pen_iterations", [](RenderOptions& o) { o.calibration.pen_iterations = 0; }},
      {"fixed_width", [](RenderOptions& o) { o.ink.fixed_width = 2, o.plot.pen_width_mm = 0.3; }},
  };
  for (const Case& c : cases) {
    RenderOptions o;
    c.set(o);
    SCOPED_TRACE(c.field);
    try {
      o.validate();
      ADD_FAILURE() << "accepted";
    } catch (const OptionError& e) {
      EXPECT_EQ(e.field(), c.field);
    }
    EXPECT_THROW(render(test::ramp_image(32, 32, 0.2, 0.8), o), OptionError);
  }
  EXPECT_NO_THROW(RenderOptions().validate());
}

// The plot stage is part of the job: the result is placed on the page with the pen's width.
TEST(RenderOptions, ThePenAndThePageAreResolvedOnce) {
  const Image image = test::ramp_image(200, 100, 0.1, 0.9);
  RenderOptions o;
  o.connect.style = Style::kMst;
  o.stipple.count = 400;
  o.stipple.max_iterations = 4;
  o.calibration.passes = 0;
  o.plot.page = parse_page("a5", true);  // 210 x 148 mm, 190 x 128 inside the margins
  o.plot.pen_width_mm = 0.8;
  const RenderResult r = render(image, o);
  const double mm_per_px = 190.0 / 200.0;           // the width binds
  EXPECT_NEAR(r.ink.width, 0.8 / mm_per_px, 1e-9);  // the pen in pixels drove equal ink
  EXPECT_NEAR(r.ink.measured_ratio, 1.0, 0.02);
  EXPECT_TRUE(r.preprocessed);  // the style's default: line styles are pre-processed
  EXPECT_DOUBLE_EQ(r.plot.mm_per_unit, 1.0);
  EXPECT_DOUBLE_EQ(r.plot.drawing.width, 210.0);
  EXPECT_DOUBLE_EQ(r.plot.drawing.line_width, 0.8);
  EXPECT_LE(r.plot.after.travel_length, r.plot.before.travel_length);
  EXPECT_NEAR(r.plot.after.drawn_length, total_length(r.drawing) * mm_per_px,
              1e-6 * r.plot.after.drawn_length);
}

// The Voronoi balance is the style's (StyleInfo::voronoi_balance): the nets' and the stipples'
// ordinary Voronoi cells hold equal ink, the tsp and mst points are the plain CCCVT's, whose
// power cells do (their Voronoi cells differ by a few per cent).
TEST(RenderOptions, TheVoronoiBalanceIsTheStyles) {
  const Image image = test::ramp_image(200, 200, 0.1, 0.9);
  for (const Style style : {Style::kTsp, Style::kMst, Style::kDelaunay, Style::kStipples}) {
    RenderOptions o;
    o.connect.style = style;
    o.stipple.count = 2000;
    o.calibration.passes = 0;
    const RenderResult r = render(image, o);
    const bool balanced = style_info(style).voronoi_balance;
    EXPECT_EQ(balanced, style != Style::kTsp && style != Style::kMst) << style_name(style);
    EXPECT_LT(r.stipples.capacity_spread, 1e-3) << style_name(style);
    if (balanced) {
      EXPECT_LT(r.stipples.voronoi_spread, 1e-3) << style_name(style);
    } else {
      EXPECT_GT(r.stipples.voronoi_spread, 5e-3) << style_name(style);
    }
  }
}

// Many points: the pen solve and the calibration run on a reduced problem first (~10,000
// points, the pen wider), then the full-size render; the result must still carry the image's
// ink with the real pen. With a pen that pays from 1.5 x 10,000 points on.
TEST(RenderOptions, APenNeedingManyPointsIsSolvedCoarseToFine) {
  const Image image = test::ramp_image(200, 200, 0.1, 0.9);
  RenderOptions o;
  o.connect.style = Style::kStipples;
  o.plot.pen_width_mm = 0.28;  // 1.12 px dots at 0.25 mm per pixel: ~20,000 dots
  o.calibration.passes = 1;
  o.stipple.max_iterations = 8;
  bool coarse = false, preview = false;
  double job = 0.0, drop = 0.0;
  o.progress = [&](const Progress& p) {
    coarse = coarse || p.stage.find("coarse") != std::string_view::npos;
    preview = preview || p.stage == "stipple preview";
    drop = std::max(drop, job - p.job);
    job = p.job;
    return true;
  };
  const RenderResult r = render(image, o);
  EXPECT_TRUE(coarse) << "no stage ran on the reduced problem";
  EXPECT_TRUE(preview) << "the full-size pass measured no preview";
  // The render returned is not the preview, which skips the Voronoi balancing (~5 % spread).
  EXPECT_LT(r.stipples.voronoi_spread, 0.01);
  // The plan is corrected as the pen's count is found; the job's figure never steps back.
  EXPECT_EQ(drop, 0.0);
  EXPECT_NEAR(job, 1.0, 0.01);
  EXPECT_GT(r.count, 15000);
  EXPECT_LT(r.count, 30000);
  EXPECT_NEAR(r.ink.width, 1.12, 1e-9);
  EXPECT_NEAR(r.ink.measured_ratio, 1.0, 0.02);
  EXPECT_EQ(r.drawing.dots.size(), static_cast<std::size_t>(r.count));
}

// 1500 points and one calibration pass: two renders, then the final tour.
RenderOptions small_tsp_with_a_pass() {
  RenderOptions o;
  o.connect.style = Style::kTsp;
  o.stipple.count = 1500;
  o.stipple.max_iterations = 6;
  o.calibration.passes = 1;
  return o;
}

// The drawing is the one tour solve_tour gives for the stipples and `tour`.
void expect_toured_as_asked(const RenderResult& r, const TourOptions& tour) {
  ASSERT_EQ(r.drawing.lines.size(), 1u);
  const std::vector<Point>& drawn = r.drawing.lines[0].points;
  const std::vector<int> order = solve_tour(r.stipples.points, tour);
  ASSERT_EQ(drawn.size(), order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    ASSERT_EQ(drawn[k].x, r.stipples.points[order[k]].x) << k;
    ASSERT_EQ(drawn[k].y, r.stipples.points[order[k]].y) << k;
  }
}

// The renders that are only measured use quick tours; the one returned is toured as asked.
TEST(RenderOptions, TheKeptRenderGetsTheTourAskedFor) {
  const Image image = test::ramp_image(120, 100, 0.1, 0.9);
  RenderOptions o = small_tsp_with_a_pass();
  const RenderResult r = render(image, o);
  expect_toured_as_asked(r, o.connect.tour);
  const std::vector<Point>& points = r.stipples.points;
  const std::vector<int> full = solve_tour(points, o.connect.tour);
  TourOptions quick = o.connect.tour;
  quick.max_kicks = 0;
  EXPECT_LT(tour_length(points, full), tour_length(points, solve_tour(points, quick)));
  EXPECT_NEAR(r.ink.measured_ratio, 1.0, 0.01);
}

// Coarse to fine: the full-size render after the preview is toured as asked at once.
TEST(RenderOptions, CoarseToFineTheKeptRenderGetsTheTourAskedFor) {
  const Image image = test::ramp_image(200, 200, 0.1, 0.9);
  RenderOptions o;
  o.connect.style = Style::kTsp;
  o.stipple.count = 30000;
  o.stipple.max_iterations = 4;
  o.calibration.passes = 1;
  // The kick count ends the tour, not the time cap (under ASan on a loaded machine the kicks
  // can take longer, and then the tour would depend on the clock).
  o.connect.tour.time_limit = 1e4;
  std::vector<std::string> stages;
  double job = 0.0, drop = 0.0;
  o.progress = [&](const Progress& p) {
    if (stages.empty() || stages.back() != p.stage) stages.emplace_back(p.stage);
    drop = std::max(drop, job - p.job);
    job = p.job;
    return true;
  };
  const RenderResult r = render(image, o);
  const std::vector<std::string> tail(stages.end() - 4, stages.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"stipple preview", "tour preview", "stipple final",
                                            "tour final"}));
  EXPECT_EQ(drop, 0.0);
  EXPECT_NEAR(job, 1.0, 1e-9);
  expect_toured_as_asked(r, o.connect.tour);
  EXPECT_NEAR(r.ink.measured_ratio, 1.0, 0.01);
}

// A render with passes runs several renders and a final tour; its progress is one figure for
// the whole job, which only grows and ends at 1, with the point count of each render.
TEST(RenderOptions, OneProgressFigureRunsThroughTheWholeJob) {
  const Image image = test::ramp_image(120, 100, 0.1, 0.9);
  RenderOptions o = small_tsp_with_a_pass();
  std::vector<double> job;
  std::vector<std::string> stages;
  bool counted = true;
  o.progress = [&](const Progress& p) {
    job.push_back(p.job);
    if (stages.empty() || stages.back() != p.stage) stages.emplace_back(p.stage);
    counted = counted && p.points == 1500;
    return true;
  };
  render(image, o);
  ASSERT_GT(job.size(), 10u);
  EXPECT_GE(job.front(), 0.0);
  for (std::size_t i = 1; i < job.size(); ++i) ASSERT_GE(job[i], job[i - 1]) << i;
  EXPECT_NEAR(job.back(), 1.0, 1e-9);
  EXPECT_TRUE(counted);
  EXPECT_EQ(stages.front(), "stipple 1/2");
  EXPECT_EQ(stages.back(), "tour final");
}

}  // namespace
}  // namespace scribble
