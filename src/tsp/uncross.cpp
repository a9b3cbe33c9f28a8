// Crossing-removal pass: a tour edge pair that properly crosses is replaced by its 2-opt
// alternative, which is strictly shorter under Euclidean distance (triangle inequality). Edges
// are bucketed in a uniform grid, so a round costs O(n) for evenly spread points.
#include "tsp/uncross.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace

void uncross(const std::vector<Point>& points, ArrayTour& tour) {
  const int n = tour.size();
  if (n < 4) return;
  double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
  for (const Point& p : points) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  const double extent = std::max(x1 - x0, y1 - y0);
  if (!(extent > 0.0)) return;
  const int side = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(n) / 2.0)), 1, 4096);
  const double cell = extent / side * (1.0 + 1e-9);
  const double tol = 1e-7;  // in cells: cells the segment passes within tol of are included
  auto cell_of = [&](double v) { return std::clamp(static_cast<int>(v), 0, side - 1); };
  std::vector<int> start(static_cast<std::size_t>(side) * side + 1);
  std::vector<int> edges;
  std::vector<int> cells;
  for (int round = 0; round < 1000; ++round) {  // each 2-opt shortens: terminates anyway
    // Every grid cell each edge (c, next(c)) passes through, column by column: a crossing
    // point's cell is registered by both edges. Bucketed by cell (counting sort).
    cells.clear();
    std::vector<int> cell_edge;
    for (int c = 0; c < n; ++c) {
      const Point& p = points[c];
      const Point& q = points[tour.next(c)];
      const double ax = (p.x - x0) / cell, ay = (p.y - y0) / cell;
      const double bx = (q.x - x0) / cell, by = (q.y - y0) / cell;
      const double lx = std::min(ax, bx), hx = std::max(ax, bx);
      const int c0 = cell_of(lx - tol), c1 = cell_of(hx + tol);
      for (int gx = c0; gx <= c1; ++gx) {
        // y range of the segment within column gx.
        const double sx0 = std::max(lx, static_cast<double>(gx));
        const double sx1 = std::min(hx, static_cast<double>(gx + 1));
        double ya = ay, yb = by;
        if (hx > lx) {
          ya = ay + (by - ay) * ((sx0 - ax) / (bx - ax));
          yb = ay + (by - ay) * ((sx1 - ax) / (bx - ax));
        }
        const int r0 = cell_of(std::min(ya, yb) - tol), r1 = cell_of(std::max(ya, yb) + tol);
        for (int gy = r0; gy <= r1; ++gy) {
          cells.push_back(gy * side + gx);
          cell_edge.push_back(c);
        }
      }
    }
    std::fill(start.begin(), start.end(), 0);
    for (int g : cells) ++start[static_cast<std::size_t>(g) + 1];
    for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    edges.assign(cells.size(), 0);
    {
      std::vector<int> fill(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < cells.size(); ++i) edges[fill[cells[i]]++] = cell_edge[i];
    }
    std::vector<std::pair<int, int>> crossings;
    struct Box {
      double x0, x1, y0, y1;
      int c;
    };
    std::vector<Box> boxes;
    for (int g = 0; g < side * side; ++g) {
      const int lo = start[g], hi = start[g + 1];
      if (hi - lo < 2) continue;
      // Sweep the cell's edges by x extent: only overlapping boxes are tested.
      boxes.clear();
      for (int i = lo; i < hi; ++i) {
        const int c = edges[i];
        const Point& a = points[c];
        const Point& b = points[tour.next(c)];
        boxes.push_back(
            {std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y), c});
      }
      std::sort(boxes.begin(), boxes.end(), [](const Box& u, const Box& v) {
        return u.x0 < v.x0 || (u.x0 == v.x0 && u.c < v.c);
      });
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        for (std::size_t j = i + 1; j < boxes.size() && boxes[j].x0 <= boxes[i].x1; ++j) {
          if (boxes[j].y0 > boxes[i].y1 || boxes[i].y0 > boxes[j].y1) continue;
          const int a = boxes[i].c, c = boxes[j].c;
          const int b = tour.next(a), e = tour.next(c);
          if (b == c || e == a) continue;
          if (proper_cross(points[a], points[b], points[c], points[e])) {
            crossings.emplace_back(std::min(a, c), std::max(a, c));
          }
        }
      }
    }
    if (crossings.empty()) return;
    std::sort(crossings.begin(), crossings.end());
    crossings.erase(std::unique(crossings.begin(), crossings.end()), crossings.end());
    for (const auto& [a, c] : crossings) {
      const int b = tour.next(a), e = tour.next(c);
      if (b == c || e == a || !proper_cross(points[a], points[b], points[c], points[e])) continue;
      // a b .. c e -> a c .. b e
      tour.reverse(b, c);
    }
  }
}

}  // namespace scribble::detail
