// Dots as a pen draws them: a plotter cannot fill a disc, it can only move a pen of one width.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "scribble/plot.hpp"

namespace scribble {
namespace {

// Turns of the spiral are this fraction of the pen apart, so neighbouring turns overlap.
constexpr double kSpiralPitch = 0.8;
// A dot up to this much wider than the pen is a tap: the pen's own dot is close enough.
constexpr double kTapSlack = 1.05;

}  // namespace

Polyline pen_dot(const Point& c, double diameter, double pen_width) {
  const double reach = 0.5 * (diameter - pen_width);  // pen centre's farthest distance
  if (!(pen_width > 0) || diameter <= kTapSlack * pen_width || !(reach > 0)) {
    return Polyline{{c, c}, false};
  }
  const double pitch = kSpiralPitch * pen_width;
  const double turns = reach / pitch;
  // Angle steps whose chords cut at most `depth` pen widths inside a circle of radius r, and
  // at least 12 per turn: the spiral's turns overlap by a fifth of the pen, so they may cut
  // 1/20 pen (inner turns take longer chords); the rim is the ink's edge, kept within 1 % of a
  // pen of the dot's.
  auto step_for = [&](double depth, double r) {
    return std::min(2.0 * std::numbers::pi / 12.0,
                    2.0 * std::acos(std::max(0.0, 1.0 - depth * pen_width / r)));
  };
  const double spiral_end = 2.0 * std::numbers::pi * turns;
  Polyline out;
  for (double a = 0.0; a < spiral_end;) {
    const double r = reach * a / spiral_end;
    out.points.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    a += step_for(0.05, std::max(r, 0.5 * pen_width));
  }
  const double rim_step = step_for(0.005, reach);
  // One full turn at the reach closes the rim.
  const auto rim = static_cast<int>(std::ceil(2.0 * std::numbers::pi / rim_step));
  for (int k = 0; k <= rim; ++k) {
    const double a = spiral_end + 2.0 * std::numbers::pi * k / rim;
    out.points.push_back({c.x + reach * std::cos(a), c.y + reach * std::sin(a)});
  }
  return out;
}

Drawing dots_as_pen_strokes(const Drawing& d, double pen_width) {
  Drawing out = d;
  out.dots.clear();
  out.lines.reserve(d.lines.size() + d.dots.size());
  for (const Point& p : d.dots) out.lines.push_back(pen_dot(p, d.dot_diameter, pen_width));
  out.line_width = pen_width;
  return out;
}

}  // namespace scribble
