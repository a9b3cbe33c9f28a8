// scribble stats: plot statistics of a scribble SVG (pen lifts, drawn and travel length,
// vertices, file size per vertex, plot-time estimate), optionally after optimising.
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "cli.hpp"
#include "plot_options.hpp"
#include "scribble/error.hpp"
#include "scribble/plot.hpp"
#include "scribble/svg_read.hpp"

namespace scribble::cli {

Runner add_stats_command(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand("stats", "Plot statistics of an SVG written by scribble");
  cmd->footer(
      "Lengths are in mm when the SVG has a physical width, else in its own units.\n\n"
      "Examples:\n"
      "  scribble stats art.svg\n"
      "  scribble stats art.svg --optimized     # what optimising the strokes would give");
  struct Args {
    std::string input;
    bool optimized = false;
    PlotSpeeds speeds;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("SVG", args->input, "SVG file written by scribble")->required();
  cmd->add_flag("--optimized", args->optimized,
                "Also report after Euler-trail merging and ordering (never more travel or pen "
                "lifts than the file has)");
  cmd->add_option("--speed", args->speeds.draw_mm_per_s, "Drawing speed mm/s (default 20)");
  cmd->add_option("--travel-speed", args->speeds.travel_mm_per_s, "Pen-up speed mm/s (default 60)");
  cmd->add_option("--pen-lift", args->speeds.seconds_per_lift,
                  "Seconds per pen lift (default 0.2)");
  (void)global;
  return [cmd, args] {
    if (!cmd->parsed()) return;
    PlotOptions po;
    po.speeds = args->speeds;
    po.optimize = false;
    po.validate();
    const SvgFile svg = read_svg_file(args->input);
    const Drawing& d = svg.drawing;
    const double bytes = static_cast<double>(std::filesystem::file_size(args->input));
    const double mm = svg.mm_per_unit;
    // In the file's own frame: its origin is where the plotter's pen starts and ends.
    po.width_mm = mm > 0 ? mm * d.width : d.width;
    const char* unit = mm > 0 ? "mm" : "units";
    auto report = [&](const char* label, const PlotResult& r) {
      const PlotStats& s = r.after;
      char pen[128] = "";
      if (!r.drawing.lines.empty()) {
        std::snprintf(pen, sizeof pen, ", line width %.4g %s", r.drawing.line_width * r.mm_per_unit,
                      unit);
      }
      if (!r.drawing.dots.empty()) {
        const std::size_t used = std::strlen(pen);
        std::snprintf(pen + used, sizeof pen - used, ", %zu dots of %.4g %s", r.drawing.dots.size(),
                      r.drawing.dot_diameter * r.mm_per_unit, unit);
      }
      std::printf(
          "%s: %zu strokes (pen lifts; lower bound %zu), %zu vertices, %zu segments, drawn "
          "%.1f %s, travel %.1f %s%s, %.1f bytes/vertex, about %.0f min\n",
          label, s.strokes, s.stroke_lower_bound, s.vertices, s.segments, s.drawn_length, unit,
          s.travel_length, unit, pen,
          s.vertices > 0 ? bytes / static_cast<double>(s.vertices) : 0.0, r.seconds / 60.0);
    };
    report(args->input.c_str(), plot(d, po));
    if (args->optimized) {
      po.optimize = true;
      report("optimized", plot(d, po));
    }
  };
}

}  // namespace scribble::cli
