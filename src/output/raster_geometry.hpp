// Geometry of the tiled coverage rasteriser (raster.cpp): regions of the sample
// grid, and the drawing's segments numbered for lookup.
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "geometry/clip.hpp"
#include "scribble/drawing.hpp"

namespace scribble::detail {

inline Point lerp(const Point& a, const Point& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

// A rectangle of the sample grid; corners on whole output pixels.
struct Region {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  Rect grown(double e) const { return {x0 - e, y0 - e, x0 + w + e, y0 + h + e}; }
};

// The drawing's segments in sample units, numbered line by line (closing segments included, a
// one-point line is one zero-length segment).
class Segments {
 public:
  Segments(const Drawing& d, double k) : d_(d), k_(k) {
    first_.reserve(d.lines.size() + 1);
    std::size_t g = 0;
    for (const Polyline& line : d.lines) {
      first_.push_back(g);
      const std::size_t n = line.points.size();
      g += n == 0 ? 0 : n == 1 ? 1 : line.closed && n > 2 ? n : n - 1;
    }
    first_.push_back(g);
  }
  std::size_t size() const { return first_.back(); }
  std::size_t first(std::size_t line) const { return first_[line]; }
  // The line holding segment g; `line` is a guess (the previous answer).
  std::size_t line_of(std::size_t g, std::size_t line) const {
    if (line + 1 < first_.size() && g >= first_[line] && g < first_[line + 1]) return line;
    return static_cast<std::size_t>(std::upper_bound(first_.begin(), first_.end(), g) -
                                    first_.begin()) -
           1;
  }
  std::pair<Point, Point> get(std::size_t line, std::size_t g) const {
    const std::vector<Point>& p = d_.lines[line].points;
    const std::size_t i = g - first_[line], n = p.size();
    const Point a = p[i], b = p[i + 1 < n ? i + 1 : 0];
    return {{a.x * k_, a.y * k_}, {b.x * k_, b.y * k_}};
  }
  // Calls f(g, a, b) for every segment in order.
  template <typename F>
  void for_each(F&& f) const {
    std::size_t g = 0;
    for (std::size_t l = 0; l < d_.lines.size(); ++l) {
      for (; g < first_[l + 1]; ++g) {
        const auto [a, b] = get(l, g);
        f(g, a, b);
      }
    }
  }

 private:
  const Drawing& d_;
  double k_;
  std::vector<std::size_t> first_;  // first segment of each line, and the total
};

}  // namespace scribble::detail
