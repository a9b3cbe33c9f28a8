// Proper crossings between a drawing's segments, in about linear time for short segments: a
// tour must have none. Segments go into a uniform grid (cells about the mean segment length),
// only pairs sharing a cell are tested, and a pair is counted in the one cell that holds the
// low corner of their boxes' overlap. Segments that share an endpoint do not cross properly.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "scribble/drawing.hpp"

namespace scribble::bench {

inline std::size_t count_crossings(const Drawing& d) {
  struct Seg {
    Point a, b;
  };
  std::vector<Seg> segs;
  double length = 0.0;
  for (const Polyline& l : d.lines) {
    const std::size_t n = l.points.size();
    for (std::size_t i = 0; i + 1 < n + (l.closed && n > 2 ? 1 : 0); ++i) {
      segs.push_back({l.points[i], l.points[(i + 1) % n]});
      length += distance(segs.back().a, segs.back().b);
    }
  }
  if (segs.size() < 2) return 0;
  const double cell = std::max(
      {length / static_cast<double>(segs.size()), std::max(d.width, d.height) / 4096.0, 1e-9});
  const int nx = static_cast<int>(d.width / cell) + 2, ny = static_cast<int>(d.height / cell) + 2;
  auto cx = [&](double x) { return std::clamp(static_cast<int>(x / cell), 0, nx - 1); };
  auto cy = [&](double y) { return std::clamp(static_cast<int>(y / cell), 0, ny - 1); };
  std::vector<std::vector<std::size_t>> grid(static_cast<std::size_t>(nx) * ny);
  for (std::size_t s = 0; s < segs.size(); ++s) {
    const Seg& g = segs[s];
    for (int y = cy(std::min(g.a.y, g.b.y)); y <= cy(std::max(g.a.y, g.b.y)); ++y) {
      for (int x = cx(std::min(g.a.x, g.b.x)); x <= cx(std::max(g.a.x, g.b.x)); ++x) {
        grid[static_cast<std::size_t>(y) * nx + x].push_back(s);
      }
    }
  }
  auto orient = [](const Point& a, const Point& b, const Point& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  std::size_t crossings = 0;
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      const std::vector<std::size_t>& in = grid[static_cast<std::size_t>(y) * nx + x];
      for (std::size_t i = 0; i < in.size(); ++i) {
        for (std::size_t j = i + 1; j < in.size(); ++j) {
          const Seg& p = segs[in[i]];
          const Seg& q = segs[in[j]];
          const double x0 = std::max(std::min(p.a.x, p.b.x), std::min(q.a.x, q.b.x));
          const double y0 = std::max(std::min(p.a.y, p.b.y), std::min(q.a.y, q.b.y));
          if (cx(x0) != x || cy(y0) != y) continue;  // counted in another cell, or apart
          if (orient(p.a, p.b, q.a) * orient(p.a, p.b, q.b) < 0 &&
              orient(q.a, q.b, p.a) * orient(q.a, q.b, p.b) < 0) {
            ++crossings;
          }
        }
      }
    }
  }
  return crossings;
}

}  // namespace scribble::bench
