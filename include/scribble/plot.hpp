// Plot-ready output: physical pages and pens, fewest pen lifts, pen-up travel, plot stats.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scribble/density.hpp"
#include "scribble/drawing.hpp"
#include "scribble/units.hpp"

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
// free end, improved with 2-opt on the stroke sequence. Dots are ordered the same way, and so
// are taps (is_tap: pen dots drawn as strokes), which join no trail and stay after the lines.
// Never returns more strokes or more pen-up travel than `drawing` has: when the rebuilt strokes
// would travel further, the given strokes are only reordered, or kept as they are.
Drawing optimize_strokes(const Drawing& drawing, const StrokeOptions& options = {});

// Where the drawing sits inside the margins along one side of the page.
enum class Align { kCentre, kStart, kEnd };  // start: left or top; end: right or bottom

struct Margins {
  double top = 10.0, right = 10.0, bottom = 10.0, left = 10.0;  // mm
};

// A physical page: the drawing (turned by `rotate`) is scaled to fit inside the margins and
// aligned there (centred by default).
struct Page {
  double width_mm = 0.0;
  double height_mm = 0.0;
  Margins margin_mm;
  Align align_x = Align::kCentre;
  Align align_y = Align::kCentre;
  int rotate = 0;  // the drawing turned clockwise on the page: 0, 90, 180 or 270 degrees
  LengthUnit unit = LengthUnit::kMm;  // the unit the page is measured in (reports use it)

  // Throws OptionError("margin_mm", "rotate" or "page") unless the margins are >= 0 and leave
  // room on the page, the turn is a quarter turn, and the sides are positive and physical.
  void validate() const;
};

// Page names: a0..a6, b4, b5, letter, legal, tabloid (= ledger), or "WxH" with a unit after
// either number ("210x297mm", "11x17in", "30x20cm"; a bare number is mm), case-insensitive.
// Named pages are portrait and WxH is as given; landscape puts the longer side across.
// Throws OptionError("page", ...) otherwise.
Page parse_page(std::string_view name, bool landscape = false);
// "10", "1cm" (all sides), "1cm 2cm" (top/bottom, left/right), "a b c" (top, sides, bottom) or
// "top right bottom left", as CSS; separated by spaces or commas. Throws OptionError("margin_mm").
Margins parse_margins(std::string_view text);
// "centre"/"center", "top", "bottom", "left", "right" or a corner such as "top-left" (the
// unnamed side stays centred). Throws OptionError("align", ...).
void parse_align(std::string_view text, Page& page);

// Where a W x H frame lands on `page` (page millimetres): turned, fitted, aligned.
Placement placement_on_page(double width, double height, const Page& page);

// Millimetres per drawing unit when `drawing` is placed on `page`.
double page_scale(const Drawing& drawing, const Page& page);

// The drawing transformed into page millimetres (frame = the page; width in mm).
Drawing place_on_page(const Drawing& drawing, const Page& page);

// A dot of `diameter` as a pen of `pen_width` draws it: a tap (pen down and up in place: a
// stroke of two equal points) when the dot is no wider than the pen, else a spiral from the
// centre out to (diameter - pen_width) / 2 with turns 0.8 pen widths apart, and one turn there.
// The pen's path stays inside the dot and its ink fills the disc.
Polyline pen_dot(const Point& centre, double diameter, double pen_width);

// `drawing` with every dot drawn by pen_dot, in order, after the lines; line width = the pen.
Drawing dots_as_pen_strokes(const Drawing& drawing, double pen_width);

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
  // Dots with a pen: their diameter in mm (0: the pen's width). Wider dots are drawn as
  // spirals (pen_dot); render() solves the point count for dots of this size.
  double dot_size_mm = 0.0;
  bool optimize = true;  // optimize_strokes: fewest pen lifts, shorter pen-up travel
  // With a pen: dots become pen strokes (dots_as_pen_strokes), as the plotter draws them.
  bool pen_dots = true;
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
  double mm_per_unit = 0.25;           // of `drawing`: 1 on a page
  std::optional<Placement> placement;  // on a page: where the source frame lies
  double width_mm = 0.0;               // physical width of `drawing`'s frame
  PlotStats before;                    // mm: placed, before optimising
  PlotStats after;                     // mm: `drawing` as it is written
  double seconds = 0.0;                // plot_seconds(after, speeds)
  // Set by render(): the tone space its darkness was drawn in, so a file written from this
  // records it (SVG) and is measured in it again.
  std::optional<ToneSpace> tone_space;
};

// The plot stage: places the drawing, optimises its strokes and measures it. Every front end
// reports these figures, so a file read back by `stats` gives the same travel and time.
PlotResult plot(const Drawing& drawing, const PlotOptions& options);

// Splits the strokes into layers of at most `max_length` drawn length each (a pen runs dry);
// one layer when max_length <= 0. Strokes are kept whole.
std::vector<Drawing> split_layers(const Drawing& drawing, double max_length);

}  // namespace scribble
