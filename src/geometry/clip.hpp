// Liang-Barsky line clipping, shared by the connect styles (segments clipped to the frame) and
// the rasteriser (segments clipped to a tile); header-only so the rasteriser's loop inlines it.
#pragma once

#include <algorithm>

#include "scribble/geometry.hpp"

namespace scribble::detail {

// The part of a->b inside `box` is a + t (b - a) for t in [t0, t1]; false when there is none
// (t0 == t1: a single point touches the box).
inline bool clip_parameters(const Point& a, const Point& b, const Rect& box, double& t0,
                            double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - box.x0, box.x1 - a.x, a.y - box.y0, box.y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      if (t > t1) return false;
      t0 = std::max(t0, t);
    } else {
      if (t < t0) return false;
      t1 = std::min(t1, t);
    }
  }
  return true;
}

}  // namespace scribble::detail
