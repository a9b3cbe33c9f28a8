#include "scribble/drawing.hpp"

#include <algorithm>

namespace scribble {
namespace {

// `p` in a w x h frame turned `rotate` degrees clockwise (y down), and back.
Point turn(const Point& p, double w, double h, int rotate) {
  switch (rotate) {
    case 90:
      return {h - p.y, p.x};
    case 180:
      return {w - p.x, h - p.y};
    case 270:
      return {p.y, w - p.x};
    default:
      return p;
  }
}

// The inverse: the opposite turn of the turned frame (h x w after a quarter turn).
Point unturn(const Point& q, double w, double h, int rotate) {
  const bool quarter = rotate == 90 || rotate == 270;
  return turn(q, quarter ? h : w, quarter ? w : h, (360 - rotate) % 360);
}

template <typename Map>
Drawing mapped(const Drawing& d, double width, double height, double scale, Map map) {
  Drawing out;
  out.width = width;
  out.height = height;
  out.line_width = d.line_width * scale;
  out.dot_diameter = d.dot_diameter * scale;
  out.lines.reserve(d.lines.size());
  for (const Polyline& l : d.lines) {
    Polyline m{{}, l.closed};
    m.points.reserve(l.points.size());
    for (const Point& p : l.points) m.points.push_back(map(p));
    out.lines.push_back(std::move(m));
  }
  out.dots.reserve(d.dots.size());
  for (const Point& p : d.dots) out.dots.push_back(map(p));
  return out;
}

}  // namespace

Point Placement::to_frame(const Point& s) const {
  const Point t = turn(s, source_width, source_height, rotate);
  return {x + scale * t.x, y + scale * t.y};
}

Point Placement::to_source(const Point& f) const {
  return unturn({(f.x - x) / scale, (f.y - y) / scale}, source_width, source_height, rotate);
}

Drawing place(const Drawing& d, const Placement& pl, double width, double height) {
  return mapped(d, width, height, pl.scale, [&](const Point& p) { return pl.to_frame(p); });
}

Drawing unplace(const Drawing& d, const Placement& pl) {
  return mapped(d, pl.source_width, pl.source_height, 1.0 / pl.scale,
                [&](const Point& p) { return pl.to_source(p); });
}

bool is_tap(const Polyline& line) {
  return !line.points.empty() && std::all_of(line.points.begin(), line.points.end(),
                                             [&](const Point& p) { return p == line.points[0]; });
}

double drawn_length(const Polyline& line) {
  double total = 0.0;
  for (std::size_t i = 1; i < line.points.size(); ++i) {
    total += distance(line.points[i - 1], line.points[i]);
  }
  if (line.closed && line.points.size() > 2) {
    total += distance(line.points.back(), line.points.front());
  }
  return total;
}

double total_length(const Drawing& drawing) {
  double total = 0.0;
  for (const Polyline& line : drawing.lines) total += drawn_length(line);
  return total;
}

std::size_t segment_count(const Drawing& drawing) {
  std::size_t count = 0;
  for (const Polyline& line : drawing.lines) {
    if (line.points.size() < 2) continue;
    count += line.points.size() - 1 + ((line.closed && line.points.size() > 2) ? 1 : 0);
  }
  return count;
}

}  // namespace scribble
