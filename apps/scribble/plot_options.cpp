#include "plot_options.hpp"

#include <cmath>
#include <cstdio>

#include "scribble/error.hpp"
#include "scribble/gcode.hpp"
#include "scribble/plot.hpp"

namespace scribble::cli {
namespace {

bool given(const PlotArgs& a, const char* flag) { return a.cmd && a.cmd->count(flag) > 0; }

std::string lengths_help(const char* what) {
  return std::string(what) + " (a length: 0.3, 0.3mm, 1cm, 2m, 0.5in, 12pt, 96px; bare = mm)";
}

std::string dialect_help() {
  std::string s = "G-code dialect:";
  for (const GcodeDialect& d : gcode_dialects()) s += " " + std::string(d.name);
  return s + " (default grbl-z); the --gcode-* flags override its settings";
}

int parse_rotate(const std::string& text) {
  for (int turn : {0, 90, 180, 270}) {
    if (text == std::to_string(turn)) return turn;
  }
  throw OptionError("rotate", "must be 0, 90, 180 or 270 degrees, got '" + text + "'");
}

// A length that must be positive when its flag is given (0 would silently mean "not set").
double positive_length(const PlotArgs& a, const char* flag, const std::string& text,
                       const std::string& field) {
  if (text.empty() && !given(a, flag)) return 0.0;
  const double mm = parse_length(text, field).mm;
  if (!(mm > 0.0)) throw OptionError(field, "must be a positive length, got '" + text + "'");
  return mm;
}

GcodeOptions gcode_options(const PlotArgs& a) {
  GcodeOptions g = gcode_dialect(a.gcode_dialect);
  if (given(a, "--gcode-pen-up")) g.pen_up = a.gcode_pen_up;
  if (given(a, "--gcode-pen-down")) g.pen_down = a.gcode_pen_down;
  if (given(a, "--gcode-dwell")) g.dwell_s = a.gcode_dwell;
  if (given(a, "--gcode-feed")) g.feed = a.gcode_feed;
  if (given(a, "--gcode-travel-feed")) g.travel_feed = a.gcode_travel_feed;
  if (given(a, "--gcode-origin")) g.origin = parse_corner(a.gcode_origin);
  if (given(a, "--gcode-mirror")) parse_mirror(a.gcode_mirror, g);
  if (given(a, "--gcode-park")) g.park = parse_park(a.gcode_park);
  g.validate();
  return g;
}

}  // namespace

void add_plot_options(CLI::App& cmd, PlotArgs& a) {
  a.cmd = &cmd;
  const std::string group = "Page, pen and plotter";
  cmd.add_option("--page", a.page,
                 "Page: a0..a6, b4, b5, letter, legal, tabloid (ledger), or WxH with a unit "
                 "(210x297mm, 11x17in, 30x20cm)")
      ->group(group);
  cmd.add_flag("--landscape", a.landscape, "Landscape page (the longer side across)")->group(group);
  cmd.add_option("--margin", a.margin,
                 lengths_help("Page margins: 1 to 4 lengths, top right bottom left as in CSS"))
      ->capture_default_str()
      ->group(group);
  cmd.add_option("--align", a.align,
                 "Where the drawing sits inside the margins: centre, top, bottom, left, right or "
                 "a corner such as top-left")
      ->capture_default_str()
      ->group(group);
  cmd.add_option("--rotate", a.rotate, "Turn the drawing clockwise on the page: 0, 90, 180, 270")
      ->group(group);
  cmd.add_option("--width", a.width,
                 lengths_help("Without --page: the drawing's physical width (default 0.25 mm "
                              "per pixel)"))
      ->group(group);
  cmd.add_option("--pen-width", a.pen_width,
                 lengths_help("Pen width: the point count is solved so the drawing's ink equals "
                              "the image's at its physical size"))
      ->group(group);
  cmd.add_option("--dot-size", a.dot_size,
                 lengths_help("Stipples with a pen: the dots' diameter, at least the pen's "
                              "(default the pen's width; wider dots are drawn as spirals)"))
      ->group(group);
  cmd.add_flag("--pen-circles", a.circles,
               "With a pen, keep dots as filled circles (default: pen taps, or spirals for dots "
               "wider than the pen, as a plotter draws them)")
      ->group(group);
  cmd.add_flag("--no-optimize", a.no_optimize,
               "Keep strokes as generated (no Euler-trail merging or pen-up ordering)")
      ->group(group);
  cmd.add_option("--layer-split-length", a.layer_split,
                 lengths_help("Split strokes into numbered layers of at most this drawn length "
                              "(pen changes)"))
      ->group(group);
  cmd.add_option("--svg-unit", a.svg_unit,
                 "Unit of the SVG's width and height: mm (default), cm, in, pt or px (for "
                 "clients that read mm as pixels)")
      ->group(group);
  cmd.add_option("--dpi", a.dpi,
                 "PNG preview: pixels per inch (default 150 on a page, else one per input "
                 "pixel)")
      ->group(group);
  PlotSpeeds& v = a.speeds;
  cmd.add_option("--speed", v.draw_mm_per_s,
                 "Plot-time estimate: drawing speed mm/s (not for G-code: its feeds are used)")
      ->capture_default_str()
      ->group(group);
  cmd.add_option("--travel-speed", v.travel_mm_per_s,
                 "Pen-up speed mm/s (not for G-code: its feeds are used)")
      ->capture_default_str()
      ->group(group);
  cmd.add_option("--pen-lift", v.seconds_per_lift, "Seconds per pen lift (G-code: plus dwells)")
      ->capture_default_str()
      ->group(group);
  const std::string gcode = "G-code";
  cmd.add_option("--gcode-dialect", a.gcode_dialect, dialect_help())->group(gcode);
  cmd.add_option("--gcode-pen-up", a.gcode_pen_up, "Pen-up command (one line)")->group(gcode);
  cmd.add_option("--gcode-pen-down", a.gcode_pen_down, "Pen-down command (one line)")->group(gcode);
  cmd.add_option("--gcode-dwell", a.gcode_dwell, "Seconds to wait after each pen move (G4)")
      ->group(gcode);
  cmd.add_option("--gcode-feed", a.gcode_feed, "Drawing feed mm/min (default 1500)")->group(gcode);
  cmd.add_option("--gcode-travel-feed", a.gcode_travel_feed, "Pen-up feed mm/min (default 3000)")
      ->group(gcode);
  cmd.add_option("--gcode-origin", a.gcode_origin,
                 "Page corner at the machine's 0,0: bottom-left (default), top-left, "
                 "bottom-right, top-right")
      ->group(gcode);
  cmd.add_option("--gcode-mirror", a.gcode_mirror,
                 "Flip the drawing on the page: x, y, xy or none (for a reversed axis)")
      ->group(gcode);
  cmd.add_option("--gcode-park", a.gcode_park,
                 "Machine X,Y (mm) where the pen waits at pen changes and at the end "
                 "(default 0,0)")
      ->group(gcode);
}

double pen_width_mm(const PlotArgs& a) {
  return positive_length(a, "--pen-width", a.pen_width, "pen_width_mm");
}

PlotOptions plot_options(const PlotArgs& a, Format format) {
  PlotOptions po;
  if (!a.page.empty()) {
    Page page = parse_page(a.page, a.landscape);
    page.margin_mm = parse_margins(a.margin);
    parse_align(a.align, page);
    page.rotate = parse_rotate(a.rotate);
    po.page = page;
  }
  po.width_mm = positive_length(a, "--width", a.width, "width_mm");
  po.pen_width_mm = pen_width_mm(a);
  po.dot_size_mm = positive_length(a, "--dot-size", a.dot_size, "dot_size_mm");
  po.optimize = !a.no_optimize;
  po.pen_dots = !a.circles;
  po.speeds = format == Format::kGcode ? gcode_speeds(gcode_options(a), a.speeds) : a.speeds;
  po.validate();
  return po;
}

WriteOptions validated_write_options(const PlotArgs& a) {
  const PlotOptions po = plot_options(a, Format::kSvg);  // throws when invalid
  WriteOptions wo;
  wo.width_mm = po.width_mm;
  wo.layer_split_length =
      positive_length(a, "--layer-split-length", a.layer_split, "layer_split_length");
  wo.svg_unit = parse_svg_unit(a.svg_unit);
  if (given(a, "--dpi")) check_dpi(a.dpi);
  wo.gcode = gcode_options(a);
  wo.validate();
  return wo;
}

std::vector<std::string> plot_warnings(const PlotArgs& a, Format format, bool dots) {
  std::vector<std::string> out;
  auto unused = [&](const char* flag, const std::string& why) {
    if (given(a, flag)) out.push_back(std::string("warning: ") + flag + " " + why);
  };
  if (a.page.empty()) {
    for (const char* f : {"--margin", "--landscape", "--align", "--rotate"}) {
      unused(f, "has no effect without --page");
    }
  } else {
    unused("--width", "has no effect with --page (the page sets the size)");
  }
  if (a.pen_width.empty()) unused("--pen-circles", "has no effect without --pen-width");
  if (!dots) {
    unused("--dot-size", "has no effect on a line style");
    unused("--pen-circles", "has no effect on a line style");
  }
  if (format != Format::kGcode) {
    for (const char* f :
         {"--gcode-dialect", "--gcode-pen-up", "--gcode-pen-down", "--gcode-dwell", "--gcode-feed",
          "--gcode-travel-feed", "--gcode-origin", "--gcode-mirror", "--gcode-park"}) {
      unused(f, "only applies to G-code output");
    }
  } else {
    for (const char* f : {"--speed", "--travel-speed"}) {
      unused(f, "is not used: the G-code's plot-time estimate follows its feeds");
    }
  }
  if (format != Format::kPng) unused("--dpi", "only applies to PNG output");
  if (format != Format::kSvg) unused("--svg-unit", "only applies to SVG output");
  return out;
}

LengthUnit report_unit(const PlotArgs& a) {
  if (!a.page.empty()) return parse_page(a.page, a.landscape).unit;
  if (!a.width.empty()) return parse_length(a.width, "width_mm").unit;
  return LengthUnit::kMm;
}

void check_png_preview(const GlobalOptions& global, const Drawing& drawing, const WriteOptions& wo,
                       double bytes_per_pixel) {
  const double w = std::ceil(drawing.width * wo.png_scale);
  const double h = std::ceil(drawing.height * wo.png_scale);
  char job[96];
  std::snprintf(job, sizeof job, "a %.0fx%.0f-pixel preview (--dpi)", w, h);
  check_bytes(global, w * h * bytes_per_pixel, job);
}

std::string write_plot(const PlotResult& r, const PlotArgs& a, const std::string& path,
                       Format format, const GlobalOptions& global) {
  const WriteOptions wo = plot_write_options(r, validated_write_options(a), a.dpi);
  // The coverage (a float per pixel), the grey image and its encoding.
  if (format == Format::kPng) check_png_preview(global, r.drawing, wo, 6.0);
  write_drawing(r.drawing, path, format, wo);
  return plot_summary(r, a, pen_width_mm(a));
}

std::string plot_summary(const PlotResult& r, const PlotArgs& a, double pen_mm) {
  const LengthUnit u = report_unit(a);
  // The pen when one is given (its dots may be wider), else the drawing's own width.
  const double own =
      (r.drawing.lines.empty() ? r.drawing.dot_diameter : r.drawing.line_width) * r.mm_per_unit;
  const double pen = pen_mm > 0 ? pen_mm : own;
  char line[512];
  std::snprintf(line, sizeof line,
                "plot: %zu pen lifts (lower bound %zu; %zu before optimising), drawn %s, travel "
                "%s (%s before), %zu vertices, pen %s, about %.0f min",
                r.after.strokes, r.after.stroke_lower_bound, r.before.strokes,
                format_length(r.after.drawn_length, u, 4).c_str(),
                format_length(r.after.travel_length, u, 4).c_str(),
                format_length(r.before.travel_length, u, 4).c_str(), r.after.vertices,
                format_length(pen, u).c_str(), r.seconds / 60.0);
  return line;
}

}  // namespace scribble::cli
