// Plot-ready output: physical pages and pens, fewest pen lifts, pen-up travel, plot stats.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scribble/drawing.hpp"

namespace scribble {

// Statistics of a drawing as a plotter draws it: each polyline (and each dot) is one stroke,
// pen up between strokes, starting and ending at the origin.
struct PlotStats {
  std::size_t strokes = 0;  // pen-down strokes (= pen lifts)
  std::size_t vertices = 0;
  std::size_t segments = 0;
  double drawn_length = 0.0;   // pen down, drawing units
  double travel_length = 0.0;  // pen up, from the origin through every stroke and back
  // Lower bound on strokes: per connected component, max(1, odd-degree vertices / 2).
  std::size_t stroke_lower_bound = 0;
};
PlotStats plot_stats(const Drawing& drawing);

struct StrokeOptions {
  bool merge = true;  // join edges into Euler trails (never drawing an edge twice)
  bool order = true;  // order and orient strokes to shorten pen-up travel
};

// Rebuilds the drawing's lines as the fewest continuous strokes: the union of all segments
// (endpoints snapped to 1e-7 units, repeats removed) is split into Euler trails — odd-degree
// vertices of each component are paired in Morton order and joined by virtual edges, an Euler
// circuit is found (Hierholzer), and cut at the virtual edges — so a component with 2k odd
// vertices becomes exactly max(1, k) strokes. Then strokes are ordered greedily by nearest
// free end, improved with 2-opt on the stroke sequence. Dots are ordered the same way.
// Never returns more strokes or more pen-up travel than `drawing` has: when the rebuilt strokes
// would travel further, the given strokes are only reordered, or kept as they are.
Drawing optimize_strokes(const Drawing& drawing, const StrokeOptions& options = {});

// A physical page: the drawing is scaled to fit inside the margins, centred.
struct Page {
  double width_mm = 0.0;  // 0: no page; the drawing's own aspect at PlotOptions width
  double height_mm = 0.0;
  double margin_mm = 10.0;
};

// "a4", "a3", "a5", "letter", "legal", "tabloid" or "WxH" / "WxHmm" (millimetres);
// landscape swaps the sides. Throws OptionError("page" or "margin_mm", ...) otherwise.
Page parse_page(const std::string& name, bool landscape, double margin_mm);

// Millimetres per drawing unit when `drawing` is placed on `page`.
double page_scale(const Drawing& drawing, const Page& page);

// The drawing transformed into page millimetres (frame = the page; width in mm).
Drawing place_on_page(const Drawing& drawing, const Page& page);

// Speeds behind the plot-time estimate.
struct PlotSpeeds {
  double draw_mm_per_s = 20.0;
  double travel_mm_per_s = 60.0;
  double seconds_per_lift = 0.2;
};

// The one plot-time formula: drawn / draw speed + travel / travel speed + lifts x lift time.
// REQUIRES: `stats_mm` in millimetres.
double plot_seconds(const PlotStats& stats_mm, const PlotSpeeds& speeds);

// `stats` with its lengths multiplied by `mm_per_unit`.
PlotStats in_mm(PlotStats stats, double mm_per_unit);

struct PlotOptions {
  // Set: the drawing is scaled to fit inside the page's margins, centred, and written in
  // page millimetres. Unset: it keeps its own units at `width_mm`.
  std::optional<Page> page;
  double width_mm = 0.0;  // without a page: physical width; <= 0 means 0.25 mm per unit
  // > 0: the pen's width in mm; the drawing is written with it (render() solves the point
  // count so that this pen lays down the image's ink).
  double pen_width_mm = 0.0;
  bool optimize = true;  // optimize_strokes: fewest pen lifts, shorter pen-up travel
  PlotSpeeds speeds;

  // Throws OptionError naming the field unless every value is finite and in range.
  void validate() const;
};

// Millimetres per drawing unit for a W x H frame under `options` (page fit, width, 0.25).
double plot_mm_per_unit(double width, double height, const PlotOptions& options);

struct PlotResult {
  // As a plotter draws it: on the page (mm, frame = the page, origin its top-left corner,
  // where the pen starts and ends), or in the drawing's own units without a page.
  Drawing drawing;
  double mm_per_unit = 0.25;  // of `drawing`: 1 on a page
  double width_mm = 0.0;      // physical width of `drawing`'s frame
  PlotStats before;           // mm: placed, before optimising
  PlotStats after;            // mm: `drawing` as it is written
  double seconds = 0.0;       // plot_seconds(after, speeds)
};

// The plot stage: places the drawing, optimises its strokes and measures it. Every front end
// reports these figures, so a file read back by `stats` gives the same travel and time.
PlotResult plot(const Drawing& drawing, const PlotOptions& options);

// Splits the strokes into layers of at most `max_length` drawn length each (a pen runs dry);
// one layer when max_length <= 0. Strokes are kept whole.
std::vector<Drawing> split_layers(const Drawing& drawing, double max_length);

}  // namespace scribble
