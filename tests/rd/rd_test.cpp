// Recursive division: equal ink, exact tiling, and the topology of the four styles checked
// geometrically (not through the links that built them).
#include "scribble/rd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numeric>
#include <random>

#include "scribble/preprocess.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

DensityMap camera_density(double contrast) {
  return preprocess(darkness(sample_image(), ToneSpace::kPixel), PreprocessOptions{contrast, 2.0});
}

DensityMap noisy_density(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> v(static_cast<std::size_t>(w) * h);
  for (double& x : v) x = u(rng) < 0.3 ? 0.0 : u(rng);  // with white holes
  return DensityMap(w, h, v);
}

TEST(RdTest, LeavesHaveEqualInkAndTileTheImage) {
  for (int n : {1, 2, 3, 7, 100, 1000}) {
    const DensityMap d = noisy_density(64, 48, static_cast<unsigned>(n));
    const Division div = divide(d, n);
    ASSERT_EQ(div.leaves.size(), static_cast<std::size_t>(n));
    double area = 0.0;
    for (int leaf : div.leaves) {
      const Rect& r = div.nodes[leaf].rect;
      EXPECT_NEAR(d.rect_mass(r.x0, r.y0, r.x1, r.y1), d.total() / n, 1e-6 * d.total() / n);
      EXPECT_GT(r.width(), 0.0);
      EXPECT_GT(r.height(), 0.0);
      area += r.width() * r.height();
    }
    EXPECT_NEAR(area, 64.0 * 48.0, 1e-6);
    if (n > 200) continue;
    // No overlaps: pairwise intersection areas are zero.
    for (std::size_t i = 0; i < div.leaves.size(); ++i) {
      for (std::size_t j = i + 1; j < div.leaves.size(); ++j) {
        const Rect& a = div.nodes[div.leaves[i]].rect;
        const Rect& b = div.nodes[div.leaves[j]].rect;
        const double ox = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
        const double oy = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
        EXPECT_FALSE(ox > 1e-9 && oy > 1e-9);
      }
    }
  }
}

TEST(RdTest, ContrastBoundsRectangleAreaRatio) {
  for (double k : {3.0, 8.0}) {
    const Division div = divide(camera_density(k), 14000);
    double lo = INFINITY, hi = 0.0;
    for (int leaf : div.leaves) {
      const Rect& r = div.nodes[leaf].rect;
      lo = std::min(lo, r.width() * r.height());
      hi = std::max(hi, r.width() * r.height());
    }
    EXPECT_LE(hi / lo, k * k * (1 + 1e-6));
    EXPECT_GT(hi / lo, 0.3 * k * k);  // and the contrast is actually used
  }
}

TEST(RdTest, AllWhiteIsAnError) {
  EXPECT_ANY_THROW(divide(DensityMap(4, 4, std::vector<double>(16, 0.0)), 3));
  EXPECT_ANY_THROW(divide(noisy_density(4, 4, 1), 0));
}

// --- geometric topology checks ---

struct Graph {
  int n;
  std::vector<std::pair<int, int>> edges;
  bool is_tree() const {
    if (static_cast<int>(edges.size()) != n - 1) return false;
    std::vector<int> p(n);
    std::iota(p.begin(), p.end(), 0);
    std::function<int(int)> root = [&](int v) { return p[v] == v ? v : p[v] = root(p[v]); };
    for (auto [a, b] : edges) {
      if (root(a) == root(b)) return false;
      p[root(a)] = root(b);
    }
    return true;
  }
};

int leaf_containing(const Division& div, const Point& q) {
  for (std::size_t i = 0; i < div.leaves.size(); ++i) {
    const Rect& r = div.nodes[div.leaves[i]].rect;
    if (q.x > r.x0 && q.x < r.x1 && q.y > r.y0 && q.y < r.y1) return static_cast<int>(i);
  }
  return -1;
}

TEST(RdTest, TreeIsASpanningTreeOfTheLeaves) {
  const Division div = divide(noisy_density(80, 60, 3), 150);
  const Drawing d = rd_drawing(div, Style::kRdTree);
  Graph g{150, {}};
  for (const Polyline& l : d.lines) {
    // Each link starts and ends at leaf points; identify them by position.
    const int a = leaf_containing(div, l.points.front());
    const int b = leaf_containing(div, l.points.back());
    ASSERT_GE(a, 0);
    ASSERT_GE(b, 0);
    g.edges.emplace_back(a, b);
  }
  EXPECT_TRUE(g.is_tree());
}

// Open length of the shared boundary of leaves a and b not covered by wall segments.
double open_length(const Rect& a, const Rect& b, const Drawing& walls) {
  bool vertical;
  double line, lo, hi;
  if (a.x1 == b.x0 || b.x1 == a.x0) {
    vertical = true, line = a.x1 == b.x0 ? a.x1 : a.x0;
    lo = std::max(a.y0, b.y0), hi = std::min(a.y1, b.y1);
  } else if (a.y1 == b.y0 || b.y1 == a.y0) {
    vertical = false, line = a.y1 == b.y0 ? a.y1 : a.y0;
    lo = std::max(a.x0, b.x0), hi = std::min(a.x1, b.x1);
  } else {
    return 0.0;
  }
  if (hi <= lo) return 0.0;
  std::vector<std::pair<double, double>> cover;
  for (const Polyline& l : walls.lines) {
    const std::size_t m = l.points.size();
    for (std::size_t i = 0; i + 1 < m + (l.closed ? 1 : 0); ++i) {
      const Point& p = l.points[i];
      const Point& q = l.points[(i + 1) % m];
      if (vertical && p.x == line && q.x == line)
        cover.emplace_back(std::min(p.y, q.y), std::max(p.y, q.y));
      if (!vertical && p.y == line && q.y == line)
        cover.emplace_back(std::min(p.x, q.x), std::max(p.x, q.x));
    }
  }
  std::sort(cover.begin(), cover.end());
  double open = 0.0, at = lo;
  for (auto [s, e] : cover) {
    if (s > at) open += std::min(s, hi) - at;
    at = std::max(at, e);
    if (at >= hi) break;
  }
  if (at < hi) open += hi - at;
  return open;
}

TEST(RdTest, MazeIsPerfect) {
  const Division div = divide(noisy_density(80, 60, 5), 120);
  const Drawing maze = rd_drawing(div, Style::kRdMaze);
  Graph g{120, {}};
  for (int i = 0; i < 120; ++i) {
    for (int j = i + 1; j < 120; ++j) {
      const double open =
          open_length(div.nodes[div.leaves[i]].rect, div.nodes[div.leaves[j]].rect, maze);
      if (open > 1e-9) g.edges.emplace_back(i, j);
    }
  }
  EXPECT_TRUE(g.is_tree()) << g.edges.size() << " passages";
}

bool segments_cross(const Point& a, const Point& b, const Point& c, const Point& d) {
  auto orient = [](const Point& p, const Point& q, const Point& r) {
    const double v = (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    return (v > 1e-12) - (v < -1e-12);
  };
  auto on_segment = [](const Point& p, const Point& q, const Point& r) {
    return std::min(p.x, q.x) - 1e-12 <= r.x && r.x <= std::max(p.x, q.x) + 1e-12 &&
           std::min(p.y, q.y) - 1e-12 <= r.y && r.y <= std::max(p.y, q.y) + 1e-12;
  };
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

void expect_simple_closed_loop(const Division& div, Style style) {
  const Drawing d = rd_drawing(div, style);
  ASSERT_EQ(d.lines.size(), 1u);
  const Polyline& loop = d.lines[0];
  ASSERT_TRUE(loop.closed);
  const std::size_t m = loop.points.size();
  ASSERT_GE(m, 4u);
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;  // adjacent through the closing segment
      ASSERT_FALSE(segments_cross(loop.points[i], loop.points[(i + 1) % m], loop.points[j],
                                  loop.points[(j + 1) % m]))
          << "segments " << i << " and " << j << " of " << m;
    }
  }
  // The loop passes through every leaf.
  std::vector<char> seen(div.leaves.size(), 0);
  for (std::size_t i = 0; i < m; ++i) {
    const Point& p = loop.points[i];
    const Point& q = loop.points[(i + 1) % m];
    const int leaf = leaf_containing(div, {0.5 * (p.x + q.x), 0.5 * (p.y + q.y)});
    if (leaf >= 0) seen[leaf] = 1;
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(div.leaves.size()));
}

TEST(RdTest, LoopIsOneSimpleClosedCurve) {
  for (int n : {1, 2, 5, 60}) {
    const Division div = divide(noisy_density(50, 40, static_cast<unsigned>(n)), n);
    expect_simple_closed_loop(div, Style::kRdLoop);
    expect_simple_closed_loop(div, Style::kRdLoopRound);
  }
}

TEST(RdTest, EdgesDrawEveryCutOnce) {
  const Division div = divide(noisy_density(40, 40, 9), 50);
  const Drawing d = rd_drawing(div, Style::kRdEdges);
  double cuts = 2.0 * (40 + 40);
  for (const DivisionNode& n : div.nodes) {
    if (n.child[0] >= 0) cuts += n.vertical_cut ? n.rect.height() : n.rect.width();
  }
  EXPECT_NEAR(total_length(d), cuts, 1e-6);
}

}  // namespace
}  // namespace scribble
