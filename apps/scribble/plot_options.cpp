#include "plot_options.hpp"

#include <cstdio>

#include "scribble/plot.hpp"

namespace scribble::cli {

void add_plot_options(CLI::App& cmd, PlotArgs& a) {
  const std::string group = "Page, pen and plotter";
  cmd.add_option("--page", a.page, "Page: a4 a3 a5 a2 letter legal tabloid or WxHmm")->group(group);
  cmd.add_flag("--landscape", a.landscape, "Landscape page")->group(group);
  cmd.add_option("--margin", a.margin_mm, "Page margin in mm")->capture_default_str()->group(group);
  cmd.add_option("--width", a.width_mm, "Without --page: physical width in mm (default 0.25 mm/px)")
      ->group(group);
  cmd.add_option("--pen-width", a.pen_width_mm,
                 "Pen width in mm: the point count is solved so the drawing's ink equals the "
                 "image's at its physical size")
      ->group(group);
  cmd.add_flag("--no-optimize", a.no_optimize,
               "Keep strokes as generated (no Euler-trail merging or pen-up ordering)")
      ->group(group);
  cmd.add_option("--layer-split-length", a.layer_split_mm,
                 "Split strokes into layers of at most this drawn length in mm (pen changes)")
      ->group(group);
  PlotSpeeds& v = a.speeds;
  cmd.add_option("--speed", v.draw_mm_per_s, "Plot-time estimate: drawing speed mm/s")
      ->capture_default_str()
      ->group(group);
  cmd.add_option("--travel-speed", v.travel_mm_per_s, "Pen-up speed mm/s")
      ->capture_default_str()
      ->group(group);
  cmd.add_option("--pen-lift", v.seconds_per_lift, "Seconds per pen lift")
      ->capture_default_str()
      ->group(group);
  WriteOptions& g = a.gcode;
  cmd.add_option("--gcode-pen-up", g.gcode_pen_up, "G-code pen-up command")
      ->capture_default_str()
      ->group(group);
  cmd.add_option("--gcode-pen-down", g.gcode_pen_down, "G-code pen-down command")
      ->capture_default_str()
      ->group(group);
  cmd.add_option("--gcode-feed", g.gcode_feed, "G-code drawing feed mm/min")
      ->capture_default_str()
      ->group(group);
  cmd.add_option("--gcode-travel-feed", g.gcode_travel_feed, "G-code travel feed mm/min")
      ->capture_default_str()
      ->group(group);
}

PlotOptions plot_options(const PlotArgs& a) {
  PlotOptions po;
  if (!a.page.empty()) po.page = parse_page(a.page, a.landscape, a.margin_mm);
  po.width_mm = a.width_mm;
  po.pen_width_mm = a.pen_width_mm;
  po.optimize = !a.no_optimize;
  po.speeds = a.speeds;
  po.validate();
  return po;
}

WriteOptions validated_write_options(const PlotArgs& a) {
  plot_options(a);  // throws when invalid
  WriteOptions wo;
  wo.width_mm = a.width_mm;
  wo.layer_split_length = a.layer_split_mm;
  wo.gcode_pen_up = a.gcode.gcode_pen_up;
  wo.gcode_pen_down = a.gcode.gcode_pen_down;
  wo.gcode_feed = a.gcode.gcode_feed;
  wo.gcode_travel_feed = a.gcode.gcode_travel_feed;
  wo.validate();
  return wo;
}

std::string write_plot(const PlotResult& r, const PlotArgs& a, const std::string& path,
                       Format format) {
  WriteOptions wo = validated_write_options(a);
  wo.width_mm = r.width_mm;
  wo.layer_split_length = a.layer_split_mm / r.mm_per_unit;
  write_drawing(r.drawing, path, format, wo);
  char line[512];
  std::snprintf(line, sizeof line,
                "plot: %zu pen lifts (lower bound %zu; %zu before optimising), drawn %.0f mm, "
                "travel %.0f mm (%.0f before), %zu vertices, pen %.3g mm, about %.0f min",
                r.after.strokes, r.after.stroke_lower_bound, r.before.strokes, r.after.drawn_length,
                r.after.travel_length, r.before.travel_length, r.after.vertices,
                r.drawing.lines.empty() ? r.drawing.dot_diameter * r.mm_per_unit
                                        : r.drawing.line_width * r.mm_per_unit,
                r.seconds / 60.0);
  return line;
}

}  // namespace scribble::cli
