// Connecting stipples into line drawings (the paper's styles and its predecessors').
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scribble/drawing.hpp"
#include "scribble/geometry.hpp"
#include "scribble/progress.hpp"
#include "scribble/style.hpp"
#include "scribble/tsp.hpp"

namespace scribble {

struct ConnectOptions {
  Style style = Style::kTsp;
  // For Style::kTsp. Unless tour.max_kicks is set (>= 0), the solver makes
  // tour.kicks_per_point * n kicks, at most kMaxKicksFromPoints, so the tour does not depend on
  // the machine's speed; tour.time_limit is then only a cap (a 1,000,000-point stipple tour
  // takes ~45 s on a 2-core machine, the A4 job's ~250,000-point one ~20 s). All 2 kicks per
  // point are cheap ones: 0.52 s instead of 1.81 s on 10,000 points with TourOptions' default
  // (1.5 of them LK-repaired), for a tour 0.39 % longer (docs/tsp.md, "Kicks from the point
  // count").
  TourOptions tour = capped_tour(60.0, 2.0, 2.0);
  ProgressCallback progress;
  // Throws OptionError naming the field (the tour's time_limit, max_kicks, ...).
  void validate() const;
};

// Connects `points` inside the frame [0, width] x [0, height]. Geometry only: line width and
// dot size are left at their defaults (apply_equal_ink in pipeline.hpp sets them).
// Voronoi-like segments are clipped to the frame, and the frame closes unbounded cells.
// Degenerate input (0-2 points, collinear, duplicates) gives the drawing that input defines:
// no triangles means no Voronoi/cubes segments; Delaunay and MST of collinear points are the
// path through them.
// RD styles need the density (see render()); connect() throws OptionError("style", ...) for them.
Drawing connect(const std::vector<Point>& points, double width, double height,
                const ConnectOptions& options);

}  // namespace scribble
