// Plot stage: Euler trails meet the lower bound and draw every edge once; stroke ordering
// shortens travel; pages and layers.
#include "scribble/plot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "geometry/segments.hpp"
#include "scribble/error.hpp"

namespace scribble {
namespace {

using Edge = std::pair<std::pair<long, long>, std::pair<long, long>>;

std::multiset<Edge> edges_of(const std::vector<Polyline>& lines) {
  std::multiset<Edge> out;
  for (const auto& s : detail::segments_of(lines)) {
    auto a = std::make_pair(std::lround(s.a.x * 1e6), std::lround(s.a.y * 1e6));
    auto b = std::make_pair(std::lround(s.b.x * 1e6), std::lround(s.b.y * 1e6));
    out.insert(a < b ? Edge{a, b} : Edge{b, a});
  }
  return out;
}

// A random graph on a grid of points: several components, many odd vertices.
Drawing random_network(unsigned seed, int edges) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> u(0, 30);
  Drawing d;
  d.width = d.height = 30;
  std::set<Edge> seen;
  while (static_cast<int>(d.lines.size()) < edges) {
    Point a{double(u(rng)), double(u(rng))};
    Point b{a.x + (u(rng) % 3) - 1, a.y + (u(rng) % 3) - 1};
    if (a == b) continue;
    auto ka = std::make_pair(std::lround(a.x * 1e6), std::lround(a.y * 1e6));
    auto kb = std::make_pair(std::lround(b.x * 1e6), std::lround(b.y * 1e6));
    if (!seen.insert(ka < kb ? Edge{ka, kb} : Edge{kb, ka}).second) continue;
    d.lines.push_back(Polyline{{a, b}, false});
  }
  return d;
}

TEST(PlotTest, EulerTrailsMeetTheLowerBoundAndDrawEachEdgeOnce) {
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    const Drawing d = random_network(seed, 600);
    const Drawing o = optimize_strokes(d);
    EXPECT_EQ(edges_of(o.lines), edges_of(d.lines));
    const PlotStats st = plot_stats(o);
    EXPECT_EQ(st.strokes, st.stroke_lower_bound);
    EXPECT_LT(st.strokes, d.lines.size() / 2);  // far fewer than one per segment
    EXPECT_NEAR(st.drawn_length, plot_stats(d).drawn_length, 1e-6);
  }
}

TEST(PlotTest, ClosedCircuitBecomesOneClosedStroke) {
  Drawing d;
  d.width = d.height = 10;
  // A square drawn as four separate segments.
  const Point p[4] = {{1, 1}, {5, 1}, {5, 5}, {1, 5}};
  for (int i = 0; i < 4; ++i) d.lines.push_back(Polyline{{p[i], p[(i + 1) % 4]}, false});
  const Drawing o = optimize_strokes(d);
  ASSERT_EQ(o.lines.size(), 1u);
  EXPECT_TRUE(o.lines[0].closed);
  EXPECT_EQ(o.lines[0].points.size(), 4u);
}

TEST(PlotTest, OrderingShortensTravel) {
  // Many short separate strokes in random order.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  Drawing d;
  d.width = d.height = 100;
  for (int i = 0; i < 2000; ++i) {
    const Point a{u(rng), u(rng)};
    d.lines.push_back(Polyline{{a, {a.x + 0.3, a.y}}, false});
  }
  StrokeOptions order_only;
  order_only.merge = false;
  const PlotStats before = plot_stats(d);
  const PlotStats after = plot_stats(optimize_strokes(d, order_only));
  EXPECT_EQ(after.strokes, before.strokes);
  // Random order travels ~ n * 52; a good order ~ 0.7 sqrt(n A) ~ 3100.
  EXPECT_LT(after.travel_length, before.travel_length / 10.0);
  EXPECT_LT(after.travel_length, 6000.0);
}

TEST(PlotTest, DotsAreOrderedToo) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  Drawing d;
  d.width = d.height = 100;
  for (int i = 0; i < 1000; ++i) d.dots.push_back({u(rng), u(rng)});
  const Drawing o = optimize_strokes(d);
  ASSERT_EQ(o.dots.size(), d.dots.size());
  EXPECT_LT(plot_stats(o).travel_length, plot_stats(d).travel_length / 5.0);
}

TEST(PlotTest, PagesAndPlacement) {
  const Page a4 = parse_page("A4");
  EXPECT_DOUBLE_EQ(a4.width_mm, 210);
  EXPECT_DOUBLE_EQ(a4.height_mm, 297);
  const Page land = parse_page("a4", true);
  EXPECT_DOUBLE_EQ(land.width_mm, 297);
  const Page custom = parse_page("100x50mm");
  EXPECT_DOUBLE_EQ(custom.width_mm, 100);  // as given
  EXPECT_DOUBLE_EQ(custom.height_mm, 50);
  EXPECT_DOUBLE_EQ(parse_page("50x100mm", true).width_mm, 100);  // landscape: longer across
  EXPECT_THROW(parse_page("a9"), Error);
  EXPECT_THROW(parse_page("10xq"), Error);
  Page tight = a4;
  tight.margin_mm = parse_margins("110");
  EXPECT_THROW(tight.validate(), OptionError);
  Drawing d;
  d.width = 512, d.height = 256;
  d.line_width = 2.0;
  d.lines.push_back(Polyline{{{0, 0}, {512, 256}}, false});
  const Drawing placed = place_on_page(d, a4);
  EXPECT_DOUBLE_EQ(placed.width, 210);
  const double s = 190.0 / 512.0;
  EXPECT_NEAR(placed.line_width, 2.0 * s, 1e-12);
  EXPECT_NEAR(placed.lines[0].points[0].x, 10.0, 1e-9);
  EXPECT_NEAR(placed.lines[0].points[1].y, 148.5 + 128 * s, 1e-9);
}

// The pages a user names, in their own units; sides given with a unit on either number.
TEST(PlotTest, PageNamesAndUnits) {
  struct Case {
    const char* name;
    double w, h;
    LengthUnit unit;
  };
  for (const Case& c :
       {Case{"a0", 841, 1189, LengthUnit::kMm}, Case{"A6", 105, 148, LengthUnit::kMm},
        Case{"a1", 594, 841, LengthUnit::kMm}, Case{"b5", 176, 250, LengthUnit::kMm},
        Case{"ledger", 279.4, 431.8, LengthUnit::kIn},
        Case{"11x17in", 279.4, 431.8, LengthUnit::kIn}, Case{"30x20cm", 300, 200, LengthUnit::kCm},
        Case{"8.5inx11in", 215.9, 279.4, LengthUnit::kIn},
        Case{"200x100", 200, 100, LengthUnit::kMm},
        Case{"800x600px", 211.667, 158.75, LengthUnit::kPx}}) {
    SCOPED_TRACE(c.name);
    const Page p = parse_page(c.name);
    EXPECT_NEAR(p.width_mm, c.w, 1e-3);
    EXPECT_NEAR(p.height_mm, c.h, 1e-3);
    EXPECT_EQ(p.unit, c.unit);
  }
  for (const char* bad :
       {"a7", "x", "10x", "x10", "10x10q", "-5x10mm", "0x10", "1e9x1e9", "10x10x10"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_page(bad), OptionError);
  }
}

TEST(PlotTest, LengthsCarryTheirUnit) {
  EXPECT_DOUBLE_EQ(parse_length("0.3", "x").mm, 0.3);
  EXPECT_DOUBLE_EQ(parse_length("0.3mm", "x").mm, 0.3);
  EXPECT_DOUBLE_EQ(parse_length("1cm", "x").mm, 10.0);
  EXPECT_DOUBLE_EQ(parse_length("0.5in", "x").mm, 12.7);
  EXPECT_DOUBLE_EQ(parse_length("0.05 IN", "x").mm, 1.27);
  EXPECT_DOUBLE_EQ(parse_length("72pt", "x").mm, 25.4);
  EXPECT_DOUBLE_EQ(parse_length("96px", "x").mm, 25.4);
  EXPECT_EQ(parse_length("2in", "x").unit, LengthUnit::kIn);
  for (const char* bad : {"", "mm", "1 furlong", "-1mm", "nan", "inf", "1e400", "0x10", "1.2.3"}) {
    SCOPED_TRACE(bad);
    try {
      parse_length(bad, "pen_width_mm");
      ADD_FAILURE() << "accepted";
    } catch (const OptionError& e) {
      EXPECT_EQ(e.field(), "pen_width_mm");
    }
  }
  EXPECT_EQ(format_length(0.3, LengthUnit::kMm), "0.3 mm");
  EXPECT_EQ(format_length(25.4, LengthUnit::kIn), "1 in");
  EXPECT_EQ(format_length(12345.6, LengthUnit::kMm, 4), "12346 mm");
}

TEST(PlotTest, MarginsAlignmentAndRotation) {
  const Margins m2 = parse_margins("1cm 20");
  EXPECT_DOUBLE_EQ(m2.top, 10);
  EXPECT_DOUBLE_EQ(m2.right, 20);
  EXPECT_DOUBLE_EQ(m2.bottom, 10);
  EXPECT_DOUBLE_EQ(m2.left, 20);
  const Margins m4 = parse_margins("1,2,3,4");
  EXPECT_DOUBLE_EQ(m4.left, 4);
  EXPECT_DOUBLE_EQ(m4.bottom, 3);
  EXPECT_THROW(parse_margins("1 2 3 4 5"), OptionError);
  for (const char* bad : {"1,,2", ",10", "10mm,", " , "})
    EXPECT_THROW(parse_margins(bad), OptionError) << bad;
  EXPECT_DOUBLE_EQ(parse_margins("1, 2").right, 2);
  EXPECT_THROW(parse_margins(""), OptionError);

  // A 200 x 100 frame on a 100 x 100 page with margins 10 / 20 / 30 / 0 (room 80 x 60).
  Page page = parse_page("100x100mm");
  page.margin_mm = parse_margins("10 20 30 0");
  Placement c = placement_on_page(200, 100, page);
  EXPECT_DOUBLE_EQ(c.scale, 0.4);  // 80 / 200
  EXPECT_DOUBLE_EQ(c.x, 0.0);
  EXPECT_DOUBLE_EQ(c.y, 10.0 + 0.5 * (60 - 40));
  parse_align("bottom-right", page);
  c = placement_on_page(200, 100, page);
  EXPECT_DOUBLE_EQ(c.y, 10.0 + 60 - 40);
  parse_align("top", page);
  c = placement_on_page(200, 100, page);
  EXPECT_DOUBLE_EQ(c.y, 10.0);
  EXPECT_EQ(page.align_x, Align::kCentre);
  EXPECT_THROW(parse_align("upper-left", page), OptionError);
  EXPECT_THROW(parse_align("top-bottom", page), OptionError);
  EXPECT_THROW(parse_align("left-right", page), OptionError);

  // Turned a quarter: the frame is 100 x 200 on the page; corners land where a clockwise
  // turn puts them, and to_source undoes it.
  for (int rotate : {90, 180, 270}) {
    page = parse_page("100x100mm");
    page.margin_mm = parse_margins("0");
    page.rotate = rotate;
    const Placement pl = placement_on_page(200, 100, page);
    EXPECT_DOUBLE_EQ(pl.scale, 0.5);
    const Point top_left = pl.to_frame({0, 0});
    if (rotate == 90) {
      EXPECT_NEAR(top_left.x, 25 + 50, 1e-9);  // top-left goes top-right
    } else if (rotate == 270) {
      EXPECT_NEAR(top_left.y, 100, 1e-9);  // ... or bottom-left
    }
    for (const Point p : {Point{0, 0}, Point{200, 0}, Point{37, 81}}) {
      const Point q = pl.to_source(pl.to_frame(p));
      EXPECT_NEAR(q.x, p.x, 1e-9);
      EXPECT_NEAR(q.y, p.y, 1e-9);
      const Point f = pl.to_frame(p);
      EXPECT_GE(f.x, -1e-9);
      EXPECT_LE(f.x, 100 + 1e-9);
      EXPECT_GE(f.y, -1e-9);
      EXPECT_LE(f.y, 100 + 1e-9);
    }
  }
  page.rotate = 45;
  EXPECT_THROW(page.validate(), OptionError);
}

// A dot as a pen draws it: a tap when it is no wider than the pen, else a spiral whose pen
// path stays inside the dot and whose ink covers it.
TEST(PlotTest, PenDotsStayInsideTheirDot) {
  const Point c{50, 40};
  const Polyline tap = pen_dot(c, 0.3, 0.3);
  ASSERT_EQ(tap.points.size(), 2u);
  EXPECT_TRUE(tap.points[0] == c && tap.points[1] == c);
  for (double ratio : {1.5, 3.0, 7.3}) {
    SCOPED_TRACE(ratio);
    const double pen = 0.5, dia = ratio * pen;
    const Polyline s = pen_dot(c, dia, pen);
    ASSERT_GT(s.points.size(), 10u);
    double reach = 0.0;
    for (const Point& p : s.points) reach = std::max(reach, distance(p, c));
    EXPECT_LE(reach, 0.5 * (dia - pen) + 1e-9);  // the ink's edge stays on the dot's rim
    EXPECT_GT(reach, 0.5 * (dia - pen) - 1e-9);
    // Every point of the disc is within half a pen of the path (1 % slack for the chords of
    // its circles): no gaps.
    Drawing one;
    one.lines = {s};
    for (int k = 0; k < 400; ++k) {
      const double a = 0.37 * k, r = 0.5 * dia * std::sqrt((k % 97) / 97.0);
      const Point q{c.x + r * std::cos(a), c.y + r * std::sin(a)};
      double near = 1e9;
      for (std::size_t i = 1; i < s.points.size(); ++i) {
        const Point u = s.points[i - 1], v = s.points[i];
        const double dx = v.x - u.x, dy = v.y - u.y, l2 = dx * dx + dy * dy;
        const double t =
            l2 > 0 ? std::clamp(((q.x - u.x) * dx + (q.y - u.y) * dy) / l2, 0.0, 1.0) : 0.0;
        near = std::min(near, distance(q, Point{u.x + t * dx, u.y + t * dy}));
      }
      EXPECT_LE(near, 0.51 * pen) << "gap at r = " << r;
    }
  }
}

// With a pen, the plot stage draws dots as pen strokes: same count of pen lifts, taps kept
// whole by the optimiser, and the stats of the written strokes.
TEST(PlotTest, WithAPenDotsBecomePenStrokes) {
  Drawing d;
  d.width = 100, d.height = 100;
  d.dot_diameter = 1.0;
  for (int k = 0; k < 50; ++k) d.dots.push_back({5.0 + (k * 37) % 90, 5.0 + (k * 53) % 90});
  PlotOptions po;
  po.page = parse_page("a6");
  po.pen_width_mm = 0.4;
  const PlotResult r = plot(d, po);
  EXPECT_TRUE(r.drawing.dots.empty());
  ASSERT_EQ(r.drawing.lines.size(), 50u);
  EXPECT_DOUBLE_EQ(r.drawing.line_width, 0.4);
  EXPECT_EQ(r.after.strokes, 50u);
  for (const Polyline& l : r.drawing.lines) EXPECT_TRUE(l.points.front() == l.points.back());
  const Drawing again = optimize_strokes(r.drawing);
  EXPECT_EQ(again.lines.size(), 50u);
  EXPECT_LE(plot_stats(again).travel_length, r.after.travel_length + 1e-9);
  po.pen_dots = false;
  EXPECT_EQ(plot(d, po).drawing.dots.size(), 50u);
}

TEST(PlotTest, LayersSplitByDrawnLength) {
  const Drawing d = random_network(7, 100);  // each segment length 1 or sqrt 2
  const auto layers = split_layers(d, 20.0);
  double total = 0.0;
  std::size_t strokes = 0;
  for (const Drawing& l : layers) {
    EXPECT_LE(total_length(l), 20.0 + 1e-9);
    total += total_length(l);
    strokes += l.lines.size();
  }
  EXPECT_NEAR(total, total_length(d), 1e-9);
  EXPECT_EQ(strokes, d.lines.size());
  EXPECT_EQ(split_layers(d, 0.0).size(), 1u);
}

}  // namespace
}  // namespace scribble

namespace scribble {
namespace {

// Optimising what is already optimised — in another frame, so the greedy order starts
// elsewhere — never makes it worse: no more pen lifts, no more pen-up travel.
TEST(PlotTest, OptimizingNeverAddsTravelOrLifts) {
  for (unsigned seed : {11u, 12u, 13u, 14u, 15u}) {
    const Drawing once = optimize_strokes(random_network(seed, 400));
    const Drawing placed = place_on_page(once, parse_page("a4"));
    const PlotStats given = plot_stats(placed);
    const PlotStats again = plot_stats(optimize_strokes(placed));
    EXPECT_LE(again.strokes, given.strokes);
    EXPECT_LE(again.travel_length, given.travel_length + 1e-9);
    EXPECT_NEAR(again.drawn_length, given.drawn_length, 1e-6);
  }
}

// The plot stage: its figures are the written drawing's own, in mm, and the time estimate is
// the one formula.
TEST(PlotTest, PlotReportsTheDrawingItReturns) {
  const Drawing d = random_network(21, 300);
  PlotOptions po;
  po.page = parse_page("a5", true);
  po.page->margin_mm = parse_margins("8");
  const PlotResult r = plot(d, po);
  EXPECT_DOUBLE_EQ(r.mm_per_unit, 1.0);
  EXPECT_DOUBLE_EQ(r.width_mm, 210.0);
  const PlotStats own = plot_stats(r.drawing);
  EXPECT_DOUBLE_EQ(r.after.travel_length, own.travel_length);
  EXPECT_DOUBLE_EQ(r.after.drawn_length, own.drawn_length);
  EXPECT_LE(r.after.strokes, r.before.strokes);
  EXPECT_LE(r.after.travel_length, r.before.travel_length);
  const double s = page_scale(d, *po.page);
  EXPECT_NEAR(r.after.drawn_length, plot_stats(d).drawn_length * s, 1e-6);
  EXPECT_DOUBLE_EQ(r.seconds, plot_seconds(r.after, po.speeds));
  EXPECT_DOUBLE_EQ(plot_seconds(r.after, po.speeds),
                   r.after.drawn_length / 20.0 + r.after.travel_length / 60.0 +
                       0.2 * static_cast<double>(r.after.strokes));
  // Without a page: the drawing's own units at 0.25 mm each, or at the given width.
  PlotOptions own_units;
  own_units.optimize = false;
  const PlotResult u = plot(d, own_units);
  EXPECT_DOUBLE_EQ(u.mm_per_unit, 0.25);
  EXPECT_NEAR(u.after.travel_length, plot_stats(d).travel_length * 0.25, 1e-9);
  own_units.width_mm = 300.0;
  EXPECT_DOUBLE_EQ(plot(d, own_units).mm_per_unit, 10.0);
  own_units.speeds.travel_mm_per_s = -1.0;
  EXPECT_THROW(plot(d, own_units), Error);
}

}  // namespace
}  // namespace scribble
