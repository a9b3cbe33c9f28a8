// The SVG writer and reader agree: a drawing written and read back has the same strokes,
// widths, dots and physical size (within the writer's 2-decimal rounding), for plain and
// page-placed drawings and with layers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "output/encode.hpp"
#include "scribble/plot.hpp"
#include "scribble/svg_read.hpp"
#include "scribble/write.hpp"

namespace scribble {
namespace {

Drawing random_drawing(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Drawing d;
  d.width = 640, d.height = 480;
  d.line_width = 1.75;
  for (int k = 0; k < 30; ++k) {
    Polyline l;
    l.closed = k % 3 == 0;
    for (int i = 0; i < 2 + k % 7; ++i) l.points.push_back({640 * u(rng), 480 * u(rng)});
    d.lines.push_back(l);
  }
  return d;
}

void expect_same(const Drawing& a, const Drawing& b, double tolerance) {
  EXPECT_NEAR(a.width, b.width, 1e-6);
  EXPECT_NEAR(a.height, b.height, 1e-6);
  EXPECT_NEAR(a.line_width, b.line_width, 1e-6);
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t k = 0; k < a.lines.size(); ++k) {
    ASSERT_EQ(a.lines[k].points.size(), b.lines[k].points.size()) << "line " << k;
    EXPECT_EQ(a.lines[k].closed, b.lines[k].closed) << "line " << k;
    for (std::size_t i = 0; i < a.lines[k].points.size(); ++i) {
      EXPECT_NEAR(a.lines[k].points[i].x, b.lines[k].points[i].x, tolerance);
      EXPECT_NEAR(a.lines[k].points[i].y, b.lines[k].points[i].y, tolerance);
    }
  }
  ASSERT_EQ(a.dots.size(), b.dots.size());
  for (std::size_t i = 0; i < a.dots.size(); ++i) {
    EXPECT_NEAR(a.dots[i].x, b.dots[i].x, tolerance);
    EXPECT_NEAR(a.dots[i].y, b.dots[i].y, tolerance);
  }
  if (!a.dots.empty()) {
    EXPECT_NEAR(a.dot_diameter, b.dot_diameter, 1e-4);
  }
}

TEST(SvgRoundTrip, StrokesWidthsAndSizeComeBack) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Drawing d = random_drawing(seed);
    WriteOptions o;
    o.width_mm = 160.0;
    const SvgFile back =
        parse_svg_file(detail::encode_vector(d, Format::kSvg, o, "x.svg"), "x.svg");
    expect_same(d, back.drawing, 0.005 + 1e-9);
    EXPECT_NEAR(back.mm_per_unit, 160.0 / 640.0, 1e-9);
  }
}

TEST(SvgRoundTrip, DotsComeBack) {
  Drawing d;
  d.width = 300, d.height = 200;
  d.dot_diameter = 2.5;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 200.0);
  for (int i = 0; i < 200; ++i) d.dots.push_back({1.5 * u(rng), u(rng)});
  const Drawing back =
      parse_svg_drawing(detail::encode_vector(d, Format::kSvg, {}, "x.svg"), "x.svg");
  expect_same(d, back, 0.005 + 1e-9);
}

// On a page and split into layers (one <g> per pen): the strokes come back in order.
TEST(SvgRoundTrip, PlacedAndLayeredDrawingsComeBack) {
  PlotOptions po;
  po.page = parse_page("a4", true);
  po.page->margin_mm = parse_margins("12");
  const PlotResult r = plot(random_drawing(4), po);
  WriteOptions o;
  o.width_mm = r.width_mm;
  o.layer_split_length = 300.0;  // mm: several layers
  const std::string svg = detail::encode_vector(r.drawing, Format::kSvg, o, "x.svg");
  EXPECT_GT(split_layers(r.drawing, 300.0).size(), 2u);
  const SvgFile back = parse_svg_file(svg, "x.svg");
  expect_same(r.drawing, back.drawing, 0.005 + 1e-9);
  EXPECT_NEAR(back.mm_per_unit, 1.0, 1e-9);
}

}  // namespace
}  // namespace scribble
