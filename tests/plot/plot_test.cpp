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
  const Page a4 = parse_page("A4", false, 10);
  EXPECT_DOUBLE_EQ(a4.width_mm, 210);
  EXPECT_DOUBLE_EQ(a4.height_mm, 297);
  const Page land = parse_page("a4", true, 10);
  EXPECT_DOUBLE_EQ(land.width_mm, 297);
  const Page custom = parse_page("100x50mm", false, 5);
  EXPECT_DOUBLE_EQ(custom.width_mm, 50);  // portrait unless --landscape
  EXPECT_DOUBLE_EQ(custom.height_mm, 100);
  EXPECT_THROW(parse_page("a9", false, 10), Error);
  EXPECT_THROW(parse_page("10xq", false, 1), Error);
  EXPECT_THROW(parse_page("a4", false, 200), Error);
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
    const Drawing placed = place_on_page(once, parse_page("a4", false, 10));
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
  po.page = parse_page("a5", true, 8);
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
