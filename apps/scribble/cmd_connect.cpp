// scribble connect: connect a given point file. With --bbox and -o - it behaves like the
// appendix program of Ahmed 2015 (EPS on stdout, %%BoundingBox, round caps and joins).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli.hpp"
#include "plot_options.hpp"
#include "scribble/connect.hpp"
#include "scribble/error.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/points.hpp"
#include "scribble/write.hpp"

namespace scribble::cli {

Runner add_connect_command(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand("connect", "Connect the stipples of a point file");
  cmd->footer(
      "POINTS is the .txt format of 'scribble stipple' (\"x y\" per line, '#' comments), or -\n"
      "for stdin. The frame comes from the file's '# scribble points W H INK' header, from\n"
      "--bbox, or from the points' extent. Line width: --line-width, else equal ink when the\n"
      "header gives the image's ink, else 0 (the thinnest line the device draws); with\n"
      "--pen-width, the pen's width at the drawing's physical size. Strokes are merged and\n"
      "ordered for the plotter as in 'render' (not with --bbox: the paper's appendix EPS).\n\n"
      "Examples:\n"
      "  scribble connect pts.txt --style delaunay -o d.svg\n"
      "  scribble connect pts.txt --style delaunay --page a4 --pen-width 0.5 -o d.svg\n"
      "  scribble connect --style voronoi --bbox 0 0 512 512 -o - < pts.txt > v.eps");
  struct Args {
    std::string input = "-", output, style = "delaunay", format;
    std::vector<double> bbox;
    double line_width = -1.0, time = ConnectOptions{}.tour.time_limit;
    PlotArgs plot;
    std::int64_t kicks = -1;
    std::uint64_t seed = 1;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("POINTS", args->input, "Point file, or - for stdin (default)");
  cmd->add_option("-o,--output", args->output,
                  "Output file (.svg .eps .pdf .png .hpgl .gcode) or -")
      ->required();
  cmd->add_option("--style", args->style, "Line style: " + style_list() + " (default delaunay)");
  cmd->add_option("--bbox", args->bbox, "XL YB XR YT: frame and EPS %%BoundingBox")->expected(4);
  cmd->add_option("--format", args->format,
                  "Output format instead of the extension's: svg, eps (default with -o -), pdf, "
                  "png, hpgl, gcode");
  cmd->add_option("--line-width", args->line_width, "Line width in point-file units");
  cmd->add_option("--kicks", args->kicks, "TSP: " + kicks_default_help());
  cmd->add_option("--time", args->time, "TSP: " + tour_time_default_help());
  add_seed_option(*cmd, args->seed, "Random seed (default 1)");
  add_plot_options(*cmd, args->plot);
  return [cmd, args, &global] {
    if (!cmd->parsed()) return;
    ConnectOptions co;
    co.style = parse_style(args->style);
    co.tour.time_limit = args->time;
    co.tour.max_kicks = args->kicks;
    co.tour.seed = args->seed;
    co.validate();
    co.progress = progress_bar(global);
    co.tour.progress = co.progress;
    const Format format = !args->format.empty() ? format_for_extension(args->format, "--format")
                          : args->output == "-" ? Format::kEps
                                                : format_for_path(args->output);
    const bool appendix = !args->bbox.empty();
    if (appendix && (!args->plot.page.empty() || !args->plot.pen_width.empty())) {
      throw Error("--bbox",
                  "draws in point-file units: it cannot be combined with --page or "
                  "--pen-width");
    }
    if (!args->plot.pen_width.empty() && args->line_width >= 0.0) {
      throw Error("--line-width", "cannot be combined with a pen width (the pen sets the width)");
    }
    if (appendix && !args->plot.layer_split.empty()) {
      throw Error("--bbox",
                  "draws in point-file units: it cannot be combined with "
                  "--layer-split-length");
    }
    WriteOptions wo = validated_write_options(args->plot);  // before any work
    const bool dots = style_info(co.style).family == StyleFamily::kDots;
    for (const std::string& w : plot_warnings(args->plot, format, dots)) summary(global, w);
    if (appendix) std::copy(args->bbox.begin(), args->bbox.end(), wo.bbox);
    wo.validate();
    PointSet set = read_points_file(args->input);
    if (set.points.empty()) throw Error(args->input == "-" ? "stdin" : args->input, "no points");
    const std::string source = args->input == "-" ? "stdin" : args->input;
    double x0 = 0.0, y0 = 0.0, w = set.width, h = set.height;
    bool from_extent = false;  // no frame given: the points' extent, moved to the origin
    if (!args->bbox.empty()) {
      x0 = args->bbox[0], y0 = args->bbox[1];
      w = args->bbox[2] - args->bbox[0], h = args->bbox[3] - args->bbox[1];
      if (!(w > 0) || !(h > 0)) throw Error("--bbox", "needs XL < XR and YB < YT");
    } else if (!(w > 0) || !(h > 0)) {
      from_extent = true;
      double x1 = 0.0, y1 = 0.0;
      for (const Point& p : set.points) {
        x0 = std::min(x0, std::floor(p.x)), y0 = std::min(y0, std::floor(p.y));
        x1 = std::max(x1, std::ceil(p.x)), y1 = std::max(y1, std::ceil(p.y));
      }
      w = std::max(x1 - x0, 1.0), h = std::max(y1 - y0, 1.0);
    }
    // Points outside a given frame are dropped (counted in the summary).
    std::vector<Point> inside;
    inside.reserve(set.points.size());
    for (const Point& p : set.points) {
      const Point q{p.x - x0, p.y - y0};
      if (q.x >= 0 && q.y >= 0 && q.x <= w && q.y <= h) inside.push_back(q);
    }
    if (inside.empty()) {
      throw Error(source, "none of the " + std::to_string(set.points.size()) +
                              " points is inside the frame");
    }
    Drawing d = connect(inside, w, h, co);
    // With a pen, the plot stage writes its width; otherwise the width is chosen here.
    if (args->plot.pen_width.empty()) {
      if (args->line_width >= 0.0) {
        (d.lines.empty() ? d.dot_diameter : d.line_width) = args->line_width;
      } else if (set.image_ink > 0.0 && args->bbox.empty()) {
        InkOptions io;
        io.target_ink = set.image_ink;
        apply_equal_ink(d, io);
      } else {
        // No ink to match: PostScript's thinnest line for the appendix EPS (as the paper's
        // program draws), else one point-file unit (SVG draws nothing at width 0).
        d.line_width = appendix ? 0.0 : 1.0;
        d.dot_diameter = 1.0;
      }
    }
    // Back to the caller's coordinates (a frame from the extent stays at the origin).
    const Point moved{from_extent ? -x0 : 0.0, from_extent ? -y0 : 0.0};
    if (from_extent) x0 = 0.0, y0 = 0.0;
    auto shift = [&](Point& p) { p.x += x0, p.y += y0; };
    for (Polyline& l : d.lines) std::for_each(l.points.begin(), l.points.end(), shift);
    std::for_each(d.dots.begin(), d.dots.end(), shift);
    if (x0 != 0.0 || y0 != 0.0) {
      if (format != Format::kEps) throw Error("--bbox", "with an offset origin needs EPS output");
      d.width = x0 + w, d.height = y0 + h;
    }
    const std::string plot_line = appendix ? std::string()
                                           : write_plot(plot(d, plot_options(args->plot, format)),
                                                        args->plot, args->output, format, global);
    if (appendix) write_drawing(d, args->output, format, wo);
    char line[384];
    std::snprintf(line, sizeof line, "%s: %zu points (%zu outside the frame), %zu segments",
                  std::string(style_name(co.style)).c_str(), inside.size(),
                  set.points.size() - inside.size(), segment_count(d));
    std::string text = line;
    if (moved.x != 0.0 || moved.y != 0.0) {
      std::snprintf(line, sizeof line,
                    "; no frame given and points at negative coordinates: the frame is their "
                    "extent, moved by (%g, %g)",
                    moved.x, moved.y);
      text += line;
    }
    summary(global, text);
    if (!plot_line.empty()) summary(global, plot_line);
  };
}

}  // namespace scribble::cli
