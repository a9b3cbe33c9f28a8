// Drawing: what the connect stage produces and every writer consumes.
#pragma once

#include <vector>

#include "scribble/geometry.hpp"

namespace scribble {

struct Polyline {
  std::vector<Point> points;  // at least 2
  bool closed = false;        // last point joins the first
};

// Strokes and dots over a W x H frame in input pixel units. Lines are stroked with
// `line_width` (round caps and joins); dots are filled discs of `dot_diameter`.
struct Drawing {
  double width = 0.0;
  double height = 0.0;
  std::vector<Polyline> lines;
  std::vector<Point> dots;
  double line_width = 1.0;
  double dot_diameter = 0.0;
};

// Where a drawing's source frame (W x H units, e.g. the input image) lies in the frame of a
// drawing placed on a page: frame point = (x, y) + scale * (source point turned `rotate`
// degrees clockwise, which makes the source H x W for 90 and 270).
struct Placement {
  double source_width = 0.0;
  double source_height = 0.0;
  double scale = 1.0;
  double x = 0.0;
  double y = 0.0;
  int rotate = 0;  // 0, 90, 180 or 270

  Point to_frame(const Point& source) const;
  Point to_source(const Point& frame) const;
};

// `placed` mapped with `to_frame` (frame width x height; widths scaled).
Drawing place(const Drawing& source, const Placement& placement, double width, double height);
// `placed` back in its source frame (frame = source_width x source_height; widths unscaled):
// a drawing on a page measured against its source image.
Drawing unplace(const Drawing& placed, const Placement& placement);

// A pen tap: a stroke that never leaves its first point (how a pen draws a dot).
bool is_tap(const Polyline& line);

// Stroked length of one polyline (its closing segment included).
double drawn_length(const Polyline& line);
// Total stroked length (each segment once, closing segments included).
double total_length(const Drawing& drawing);
// Number of straight segments in all lines.
std::size_t segment_count(const Drawing& drawing);

}  // namespace scribble
