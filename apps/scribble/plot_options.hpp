// Page, pen and plotter options shared by the commands that write drawings (render, connect).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli.hpp"
#include "scribble/drawing.hpp"
#include "scribble/plot.hpp"
#include "scribble/units.hpp"
#include "scribble/write.hpp"

namespace scribble::cli {

// The flags as typed; lengths are text with an optional unit (a bare number is mm).
struct PlotArgs {
  CLI::App* cmd = nullptr;  // to tell which flags were given
  std::string page;         // empty: no page
  bool landscape = false;
  std::string margin = "10mm";
  std::string align = "centre";
  std::string rotate = "0";
  std::string width;      // without a page: physical width (default 0.25 mm per pixel)
  std::string pen_width;  // a real pen; the point count is solved for equal ink
  std::string dot_size;   // dots with a pen: their diameter (default the pen's width)
  bool no_optimize = false;
  bool circles = false;     // keep dots as filled circles even with a pen
  std::string layer_split;  // split strokes into layers of this drawn length
  std::string svg_unit = "mm";
  double dpi = 0.0;   // PNG: pixels per inch (0: 150 on a page, else 1 per pixel)
  PlotSpeeds speeds;  // plot-time estimate; defaults are the library's
  std::string gcode_dialect = "grbl-z";
  std::string gcode_pen_up, gcode_pen_down, gcode_origin, gcode_mirror, gcode_park;
  double gcode_dwell = 0.0, gcode_feed = 0.0, gcode_travel_feed = 0.0;
};

void add_plot_options(CLI::App& cmd, PlotArgs& args);

// The library's plot options from the flags (page parsed, values checked; for G-code the
// time estimate follows its feeds): throws Error.
PlotOptions plot_options(const PlotArgs& args, Format format);
// The pen width in mm (0 without --pen-width).
double pen_width_mm(const PlotArgs& args);

// Checks every page, pen and plotter option (before any work is done) and returns the write
// options they give. Throws Error naming the flag.
WriteOptions validated_write_options(const PlotArgs& args);

// One line per flag that is given but has no effect, or is overridden (for `format`, and a
// drawing of dots or of lines).
std::vector<std::string> plot_warnings(const PlotArgs& args, Format format, bool dots);

// The unit reports use: the page's, else --width's, else mm.
LengthUnit report_unit(const PlotArgs& args);

// The plot statistics line of one plotted drawing: pen lifts, lengths, vertices, the pen
// (`pen_mm` when > 0, else the drawing's own width) and the time.
std::string plot_summary(const PlotResult& plotted, const PlotArgs& args, double pen_mm);

// Refuses (under --max-memory) a PNG preview of `drawing` at the options' scale whose buffers
// take `bytes_per_pixel` each.
void check_png_preview(const GlobalOptions& global, const Drawing& drawing, const WriteOptions& wo,
                       double bytes_per_pixel);

// Writes the plot stage's drawing and returns a one-line report of pen lifts, drawn and travel
// length and plot time (the G-code's feeds when writing G-code).
std::string write_plot(const PlotResult& plotted, const PlotArgs& args, const std::string& path,
                       Format format, const GlobalOptions& global);

}  // namespace scribble::cli
