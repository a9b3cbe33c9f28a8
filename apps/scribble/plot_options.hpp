// Page, pen and plotter options shared by the commands that write drawings (render, connect).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "cli.hpp"
#include "scribble/drawing.hpp"
#include "scribble/plot.hpp"
#include "scribble/write.hpp"

namespace scribble::cli {

struct PlotArgs {
  std::string page;  // empty: no page
  bool landscape = false;
  double margin_mm = Page{}.margin_mm;
  double width_mm = 0.0;      // without a page: physical width (default 0.25 mm per pixel)
  double pen_width_mm = 0.0;  // > 0: a real pen; the point count is solved for equal ink
  bool no_optimize = false;
  double layer_split_mm = 0.0;  // split strokes into layers of this drawn length
  PlotSpeeds speeds;            // plot-time estimate; defaults are the library's
  WriteOptions gcode;  // G-code pen commands and feeds (only those fields are set from flags)
};

void add_plot_options(CLI::App& cmd, PlotArgs& args);

// The library's plot options from the flags (page parsed, values checked): throws Error.
PlotOptions plot_options(const PlotArgs& args);

// Checks every page, pen and plotter option (before any work is done) and returns the write
// options they give. Throws Error naming the flag.
WriteOptions validated_write_options(const PlotArgs& args);

// Writes the plot stage's drawing and returns a one-line report of pen lifts, drawn and travel
// length (mm) and plot time.
std::string write_plot(const PlotResult& plotted, const PlotArgs& args, const std::string& path,
                       Format format);

}  // namespace scribble::cli
