// Connect styles: MST correctness against brute-force Prim, frame clipping, no duplicate
// segments, degenerate inputs.
#include "scribble/connect.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>

#include "geometry/segments.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

using test::random_points;

using Seg = std::pair<std::pair<double, double>, std::pair<double, double>>;

// All straight segments of a drawing, each normalised (smaller endpoint first) and rounded.
std::vector<Seg> segments_of(const Drawing& d) {
  std::vector<Seg> out;
  auto r = [](double v) { return std::round(v * 1e6) / 1e6; };
  for (const Polyline& l : d.lines) {
    const std::size_t n = l.points.size();
    for (std::size_t i = 0; i + 1 < n + (l.closed ? 1 : 0); ++i) {
      const Point& a = l.points[i];
      const Point& b = l.points[(i + 1) % n];
      auto pa = std::make_pair(r(a.x), r(a.y)), pb = std::make_pair(r(b.x), r(b.y));
      out.push_back(pa < pb ? Seg{pa, pb} : Seg{pb, pa});
    }
  }
  return out;
}

Drawing run(Style s, const std::vector<Point>& p, double w = 100.0, double h = 80.0) {
  ConnectOptions o;
  o.style = s;
  o.tour.time_limit = 0.05;
  return connect(p, w, h, o);
}

double prim_length(const std::vector<Point>& p) {
  const std::size_t n = p.size();
  std::vector<double> best(n, INFINITY);
  std::vector<char> in(n, 0);
  best[0] = 0.0;
  double total = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t v = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!in[i] && (v == n || best[i] < best[v])) v = i;
    in[v] = 1;
    total += best[v];
    for (std::size_t i = 0; i < n; ++i)
      if (!in[i]) best[i] = std::min(best[i], distance(p[v], p[i]));
  }
  return total;
}

TEST(ConnectTest, MstIsSpanningTreeOfPrimLength) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto pts = random_points(400, seed);
    const Drawing d = run(Style::kMst, pts);
    const auto segs = segments_of(d);
    EXPECT_EQ(segs.size(), pts.size() - 1);
    EXPECT_NEAR(total_length(d), prim_length(pts), 1e-6 * prim_length(pts));
    // Connected: union-find over endpoints.
    std::map<std::pair<double, double>, int> id;
    std::vector<int> parent;
    auto get = [&](std::pair<double, double> k) {
      auto [it, added] = id.emplace(k, static_cast<int>(parent.size()));
      if (added) parent.push_back(it->second);
      return it->second;
    };
    std::function<int(int)> root = [&](int v) {
      return parent[v] == v ? v : parent[v] = root(parent[v]);
    };
    for (auto& s : segs) parent[root(get(s.first))] = root(get(s.second));
    std::set<int> roots;
    for (auto& [k, v] : id) roots.insert(root(v));
    EXPECT_EQ(roots.size(), 1u);
    EXPECT_EQ(id.size(), pts.size());
  }
}

TEST(ConnectTest, NoDuplicateSegmentsInAnyStyle) {
  // A grid is the worst case: cocircular points give triangles with equal circumcentres.
  std::vector<Point> grid;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 10; ++x) grid.push_back({5.0 + 10.0 * x, 5.0 + 10.0 * y});
  for (const auto& pts : {random_points(500, 7, 100.0, 80.0), grid}) {
    for (Style s : {Style::kMst, Style::kDelaunay, Style::kVoronoi, Style::kCubes, Style::kOrganic,
                    Style::kCubesEven}) {
      auto segs = segments_of(run(s, pts));
      ASSERT_FALSE(segs.empty()) << style_name(s);
      const std::size_t n = segs.size();
      std::sort(segs.begin(), segs.end());
      segs.erase(std::unique(segs.begin(), segs.end()), segs.end());
      EXPECT_EQ(segs.size(), n) << style_name(s);
      for (const auto& [a, b] : segs) EXPECT_NE(a, b) << style_name(s);
    }
  }
}

TEST(ConnectTest, DualStylesStayInsideTheFrame) {
  // Points near the border make circumcentres fall far outside.
  auto pts = random_points(300, 11, 100.0, 80.0);
  pts.push_back({0.01, 40.0});
  pts.push_back({99.99, 0.02});
  for (Style s : {Style::kVoronoi, Style::kCubes, Style::kOrganic, Style::kCubesEven}) {
    const Drawing d = run(s, pts);
    for (const Polyline& l : d.lines) {
      for (const Point& p : l.points) {
        EXPECT_GE(p.x, -1e-9);
        EXPECT_LE(p.x, 100.0 + 1e-9);
        EXPECT_GE(p.y, -1e-9);
        EXPECT_LE(p.y, 80.0 + 1e-9);
      }
    }
  }
}

TEST(ConnectTest, VoronoiCellsAreClosedByTheFrame) {
  // Every vertex of the Voronoi drawing has degree >= 2 (no dangling rays), since the frame
  // closes the unbounded cells; interior vertices have degree 3 for points in general position.
  const Drawing d = run(Style::kVoronoi, random_points(200, 5, 100.0, 80.0));
  std::map<std::pair<double, double>, int> degree;
  for (const auto& [a, b] : segments_of(d)) ++degree[a], ++degree[b];
  for (const auto& [v, k] : degree) EXPECT_GE(k, 2) << v.first << "," << v.second;
}

// Vertices of the convex hull (Andrew's monotone chain; collinear points on it not counted).
std::size_t hull_size(std::vector<Point> p) {
  std::sort(p.begin(), p.end(),
            [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto cross = [](const Point& o, const Point& a, const Point& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<Point> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower hull
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  return k - 1;
}

// Euler's formula for a triangulation of n points in general position with h on the hull:
// exactly 3n - 3 - h edges, none missing, none extra.
TEST(ConnectTest, DelaunayEdgeCountFollowsEuler) {
  for (unsigned seed : {9u, 10u, 11u}) {
    for (int n : {5, 100, 2000}) {
      const auto pts = random_points(n, seed, 100.0, 80.0);
      const auto segs = segments_of(run(Style::kDelaunay, pts));
      EXPECT_EQ(segs.size(), 3 * pts.size() - 3 - hull_size(pts)) << "n " << n;
    }
  }
}

TEST(ConnectTest, DegenerateInputs) {
  for (Style s : {Style::kMst, Style::kDelaunay, Style::kVoronoi, Style::kCubes, Style::kOrganic,
                  Style::kCubesEven, Style::kTsp, Style::kStipples}) {
    EXPECT_TRUE(run(s, {}).lines.empty()) << style_name(s);
    EXPECT_TRUE(run(s, {{5, 5}}).lines.empty()) << style_name(s);
    const Drawing two = run(s, {{1, 1}, {9, 9}});
    const Drawing line = run(s, {{1, 1}, {3, 3}, {2, 2}, {4, 4}});
    const Drawing same = run(s, {{2, 2}, {2, 2}, {2, 2}});
    if (s == Style::kMst || s == Style::kDelaunay) {
      EXPECT_EQ(segments_of(two).size(), 1u);
      EXPECT_EQ(segments_of(line).size(), 3u);  // the path through collinear points
      EXPECT_TRUE(segments_of(same).empty());
    }
    if (s == Style::kVoronoi || s == Style::kCubes) {
      EXPECT_TRUE(line.lines.empty());  // no triangles, no cells
    }
  }
  const Drawing dup = run(Style::kDelaunay, {{0, 0}, {50, 0}, {0, 50}, {50, 0}});
  EXPECT_EQ(segments_of(dup).size(), 3u);
}

// The tsp style's tour makes 2 kicks per point by default (TourOptions::kicks_per_point, at
// most kMaxKicksFromPoints), all cheap ones, so it does not depend on the machine's speed; an
// explicit max_kicks wins.
TEST(ConnectTest, TspMakesTwoKicksPerPoint) {
  const auto p = random_points(200, 5, 100.0, 80.0);
  ConnectOptions o;
  EXPECT_EQ(o.tour.kicks_per_point, 2.0);
  EXPECT_EQ(o.tour.cheap_kicks_per_point, 2.0);
  EXPECT_EQ(o.tour.max_kicks, -1);
  o.tour.time_limit = 1000.0;
  for (const std::int64_t kicks : {std::int64_t{-1}, std::int64_t{50}}) {
    o.tour.max_kicks = kicks;
    const Drawing d = connect(p, 100.0, 80.0, o);
    TourOptions t;
    t.time_limit = 1000.0;
    t.max_kicks = kicks < 0 ? 400 : kicks;
    t.cheap_kicks_per_point = 2.0;
    const std::vector<int> order = solve_tour(p, t);
    ASSERT_EQ(d.lines.size(), 1u);
    ASSERT_EQ(d.lines[0].points.size(), order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      EXPECT_EQ(d.lines[0].points[i], p[static_cast<std::size_t>(order[i])]) << kicks;
    }
  }
}

TEST(ConnectTest, ChainingKeepsEverySegmentOnce) {
  std::vector<detail::Segment> segs;
  const auto pts = random_points(50, 3, 100.0, 80.0);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) segs.push_back({pts[i], pts[i + 1]});
  segs.push_back({pts[0], pts[1]});  // repeat
  segs.push_back({pts[2], pts[1]});  // repeat reversed
  segs.push_back({pts[5], pts[5]});  // zero length
  Drawing d;
  d.lines = detail::chain_segments(segs);
  EXPECT_EQ(segments_of(d).size(), pts.size() - 1);
  EXPECT_EQ(d.lines.size(), 1u);  // a path chains into one polyline
}

TEST(ConnectTest, ClipSegment) {
  detail::Segment s{{-10, 5}, {20, 5}};
  ASSERT_TRUE(detail::clip_segment(s, Rect{0, 0, 10, 10}));
  EXPECT_DOUBLE_EQ(s.a.x, 0.0);
  EXPECT_DOUBLE_EQ(s.b.x, 10.0);
  detail::Segment out{{-10, -5}, {-1, -1}};
  EXPECT_FALSE(detail::clip_segment(out, Rect{0, 0, 10, 10}));
}

}  // namespace
}  // namespace scribble
