// Crossing-removal pass: a tour edge pair that properly crosses is replaced by its 2-opt
// alternative, which is strictly shorter under Euclidean distance (triangle inequality). Edges
// are bucketed in a uniform grid: one sweep of every cell finds the crossings of the tour as
// given; after that only the edges the 2-opt moves create are checked, each against the edges
// in the cells it passes through, so the cost is O(n) for evenly spread points plus the moves.
#include "tsp/uncross.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

namespace scribble::detail {

namespace {

double orient(const Point& a, const Point& b, const Point& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool proper_cross(const Point& a, const Point& b, const Point& c, const Point& e) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, e);
  const double o3 = orient(c, e, a), o4 = orient(c, e, b);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

// A square grid over the points' bounding box.
class Grid {
 public:
  Grid(const std::vector<Point>& points, int side) : side_(side) {
    double x1 = points[0].x, y1 = points[0].y;
    x0_ = x1, y0_ = y1;
    for (const Point& p : points) {
      x0_ = std::min(x0_, p.x);
      x1 = std::max(x1, p.x);
      y0_ = std::min(y0_, p.y);
      y1 = std::max(y1, p.y);
    }
    extent_ = std::max(x1 - x0_, y1 - y0_);
    cell_ = extent_ / side * (1.0 + 1e-9);
  }
  double extent() const { return extent_; }
  int cells() const { return side_ * side_; }

  // Calls f(cell) for every cell the segment pq passes through or within a tiny tolerance of,
  // column by column (a crossing point's cell is visited for both segments), until f returns
  // true; returns whether it did.
  template <class F>
  bool visit(const Point& p, const Point& q, F&& f) const {
    constexpr double kTol = 1e-7;  // in cells
    const double ax = (p.x - x0_) / cell_, ay = (p.y - y0_) / cell_;
    const double bx = (q.x - x0_) / cell_, by = (q.y - y0_) / cell_;
    const double lx = std::min(ax, bx), hx = std::max(ax, bx);
    const int c0 = clamp(lx - kTol), c1 = clamp(hx + kTol);
    for (int gx = c0; gx <= c1; ++gx) {
      // y range of the segment within column gx.
      const double sx0 = std::max(lx, static_cast<double>(gx));
      const double sx1 = std::min(hx, static_cast<double>(gx + 1));
      double ya = ay, yb = by;
      if (hx > lx) {
        ya = ay + (by - ay) * ((sx0 - ax) / (bx - ax));
        yb = ay + (by - ay) * ((sx1 - ax) / (bx - ax));
      }
      const int r0 = clamp(std::min(ya, yb) - kTol), r1 = clamp(std::max(ya, yb) + kTol);
      for (int gy = r0; gy <= r1; ++gy) {
        if (f(gy * side_ + gx)) return true;
      }
    }
    return false;
  }

 private:
  int clamp(double v) const { return std::clamp(static_cast<int>(v), 0, side_ - 1); }
  int side_;
  double x0_, y0_, extent_, cell_;
};

struct Box {
  double x0, x1, y0, y1;
  int edge;
};

Box box_of(const Point& a, const Point& b, int edge) {
  return {std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y), edge};
}

bool overlap(const Box& u, const Box& v) {
  return u.x0 <= v.x1 && v.x0 <= u.x1 && u.y0 <= v.y1 && v.y0 <= u.y1;
}

}  // namespace

void uncross(const std::vector<Point>& points, ArrayTour& tour) {
  const int n = tour.size();
  if (n < 4) return;
  const Grid grid(points, std::clamp(static_cast<int>(std::sqrt(n / 2.0)), 1, 4096));
  if (!(grid.extent() > 0.0)) return;

  // Every edge ever in the tour, by its end cities; the first n are the tour's as given (edge c
  // leaves city c). An edge is current while its ends are tour neighbours: a reversal turns the
  // edges inside the reversed path around, so an edge is found again by its ends.
  std::vector<std::array<int, 2>> edge(static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) edge[c] = {c, tour.next(c)};
  // The given edges by cell (counting sort), then the created ones, by cell, on the side.
  std::vector<int> start(static_cast<std::size_t>(grid.cells()) + 1, 0);
  std::vector<int> in_cell;
  {
    std::vector<int> cell_of, edge_of;
    for (int c = 0; c < n; ++c) {
      grid.visit(points[c], points[edge[c][1]], [&](int g) {
        cell_of.push_back(g);
        edge_of.push_back(c);
        return false;
      });
    }
    for (int g : cell_of) ++start[static_cast<std::size_t>(g) + 1];
    for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    in_cell.resize(cell_of.size());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < cell_of.size(); ++i) in_cell[fill[cell_of[i]]++] = edge_of[i];
  }
  std::unordered_map<int, std::vector<int>> created_in_cell;

  // Orients edge {u, v} as the tour runs (u first); false if it is no longer a tour edge.
  const auto current = [&](int& u, int& v) {
    if (tour.next(v) == u) std::swap(u, v);
    return tour.next(u) == v;
  };
  std::vector<int> unchecked;  // created edges, to be checked against their cells
  // Each move shortens the tour, so the moves end; the cap only guards against orientation
  // tests that round inconsistently on nearly collinear points (never reached in tests).
  std::int64_t moves_left = 100 * static_cast<std::int64_t>(n) + 1000;
  // The 2-opt move of edges i and j if both are current and cross: a b .. c e -> a c .. b e.
  const auto untangle = [&](int i, int j) {
    auto [a, b] = edge[i];
    auto [c, e] = edge[j];
    if (moves_left == 0 || !current(a, b) || !current(c, e) || b == c || e == a) return false;
    if (!proper_cross(points[a], points[b], points[c], points[e])) return false;
    tour.reverse(b, c);
    --moves_left;
    for (const std::array<int, 2> made : {std::array<int, 2>{a, c}, std::array<int, 2>{b, e}}) {
      const int id = static_cast<int>(edge.size());
      edge.push_back(made);
      grid.visit(points[made[0]], points[made[1]], [&](int g) {
        created_in_cell[g].push_back(id);
        return false;
      });
      unchecked.push_back(id);
    }
    return true;
  };

  // The sweep: every pair of the given edges that shares a cell and whose boxes overlap (boxes
  // sorted by x), in the order of their first city.
  std::vector<std::pair<int, int>> crossings;
  std::vector<Box> boxes;
  for (int g = 0; g < grid.cells(); ++g) {
    const int lo = start[g], hi = start[g + 1];
    if (hi - lo < 2) continue;
    boxes.clear();
    for (int i = lo; i < hi; ++i) {
      const int c = in_cell[i];
      boxes.push_back(box_of(points[c], points[edge[c][1]], c));
    }
    std::sort(boxes.begin(), boxes.end(), [](const Box& u, const Box& v) {
      return u.x0 < v.x0 || (u.x0 == v.x0 && u.edge < v.edge);
    });
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      for (std::size_t j = i + 1; j < boxes.size() && boxes[j].x0 <= boxes[i].x1; ++j) {
        if (!overlap(boxes[i], boxes[j])) continue;
        const int a = boxes[i].edge, c = boxes[j].edge;
        const int b = edge[a][1], e = edge[c][1];
        if (b != c && e != a && proper_cross(points[a], points[b], points[c], points[e])) {
          crossings.emplace_back(std::min(a, c), std::max(a, c));
        }
      }
    }
  }
  std::sort(crossings.begin(), crossings.end());
  crossings.erase(std::unique(crossings.begin(), crossings.end()), crossings.end());
  for (const auto& [i, j] : crossings) untangle(i, j);

  // Each created edge against every edge in its cells. A crossing left at the end would need
  // two current edges of which the later-made one was checked while the other was current.
  while (!unchecked.empty()) {
    const int i = unchecked.back();
    unchecked.pop_back();
    auto [a, b] = edge[i];
    if (!current(a, b)) continue;
    const Box bi = box_of(points[a], points[b], i);
    grid.visit(points[a], points[b], [&](int g) {
      const auto hit = [&](int j) {
        return j != i && overlap(bi, box_of(points[edge[j][0]], points[edge[j][1]], j)) &&
               untangle(i, j);
      };
      for (int s = start[g]; s < start[g + 1]; ++s) {
        if (hit(in_cell[s])) return true;
      }
      const auto made = created_in_cell.find(g);
      if (made == created_in_cell.end()) return false;
      // untangle appends to these lists: index, and stop at the first move.
      for (std::size_t s = 0; s < made->second.size(); ++s) {
        if (hit(made->second[s])) return true;
      }
      return false;
    });
  }
}

}  // namespace scribble::detail
