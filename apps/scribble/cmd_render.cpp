// scribble render: the whole pipeline (pre-processing, stippling, connecting, equal ink).
#include <chrono>
#include <cstdio>

#include "cli.hpp"
#include "plot_options.hpp"
#include "render_args.hpp"
#include "scribble/error.hpp"
#include "scribble/evaluate.hpp"
#include "scribble/evaluate_colour.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/plot.hpp"
#include "scribble/units.hpp"
#include "scribble/write.hpp"

namespace scribble::cli {
namespace {

// A render can succeed and still not be what was asked for: say so.
void warn_if_degenerate(const GlobalOptions& global, const RenderResult& r, bool fixed_width) {
  const double ratio = r.ink.measured_ratio;
  char line[256];
  if (r.count > r.image_ink) {
    std::snprintf(line, sizeof line,
                  "warning: %d points for an image whose ink covers %.1f pixels: the points "
                  "crowd into a few pixels (use fewer points or a larger image)",
                  r.count, r.image_ink);
    summary(global, line);
  }
  const bool off = fixed_width ? !(ratio > 0.01) : !(ratio > 0.8 && ratio < 1.25);
  if (!off) return;
  std::snprintf(line, sizeof line,
                "warning: the drawing carries %.1f %% of the image's ink with %d points%s",
                100.0 * ratio, r.count,
                ratio < 1.0 ? " (too few points, or a pen too thin, for this image and style)"
                            : " (a pen too wide, or too many points, for this image and style)");
  summary(global, line);
}

// The render line of one drawing (or one pen's layer, after `prefix`).
std::string render_line(const std::string& prefix, const RenderResult& r, const RenderOptions& ro,
                        const Image& image, const PlotArgs& plot) {
  const bool dots = style_info(ro.connect.style).family == StyleFamily::kDots;
  const double mm = plot_mm_per_unit(image.width, image.height, ro.plot);
  char line[512];
  std::snprintf(
      line, sizeof line,
      "%s%s: %d points, %s, %s %s (%.3f px, nominal %.3f px), length %.0f px, "
      "%zu segments, ink ratio %.3f (nominal %.3f)",
      prefix.c_str(), std::string(style_name(ro.connect.style)).c_str(), r.count,
      r.preprocessed ? "pre-processed" : "not pre-processed", dots ? "dot diameter" : "line width",
      format_length(r.ink.width * mm, report_unit(plot)).c_str(), r.ink.width, r.ink.nominal_width,
      r.ink.length, r.ink.segments, r.ink.measured_ratio, r.ink.nominal_ratio);
  return line;
}

// --pens / --pen-file: one layer per pen, written in one file, reported per pen.
void render_in_colour(const GlobalOptions& global, const std::vector<Pen>& pens,
                      const RenderOptions& ro, const RenderArgs& args, const std::string& input,
                      const std::string& output, Format format) {
  const auto start = std::chrono::steady_clock::now();
  if (format == Format::kEps) {
    throw Error(output, "EPS holds one pen; write colour as SVG, PDF, PNG, HPGL or G-code");
  }
  const Image image = load_input(input, global, true);
  check_memory(global, image.width, image.height, ro.stipple.count);
  ColourOptions colour;
  colour.pens = pens;
  const ColourRenderResult r = render_colour(image, colour, ro);
  std::vector<InkLayer> plotted, drawn;
  std::vector<double> targets;
  int total = 0;
  double ink = 0.0;
  for (const PenRender& p : r.pens) ink += p.target_ink;
  const PlotResult* placed = nullptr;  // the first drawn pen's: all share the frame
  for (const PenRender& p : r.pens) {
    char head[160];
    std::snprintf(head, sizeof head, "pen %s: %.1f %% of the ink", p.pen.name.c_str(),
                  100.0 * p.target_ink / ink);
    if (!p.drawn) {
      summary(global, std::string(head) + ", not drawn (too little ink)");
      continue;
    }
    summary(global, render_line(std::string(head) + ", ", p.render, ro, image, args.plot));
    const double pen_mm = p.pen.width_mm > 0 ? p.pen.width_mm : pen_width_mm(args.plot);
    summary(global, "pen " + p.pen.name + " " + plot_summary(p.render.plot, args.plot, pen_mm));
    plotted.push_back({p.render.plot.drawing, p.pen});
    drawn.push_back({p.render.drawing, p.pen});
    targets.push_back(p.target_ink);
    total += p.render.count;
    if (placed == nullptr) placed = &p.render.plot;
  }
  if (placed == nullptr) {
    throw Error("--points", "too few for any pen: each pen drawn needs at least " +
                                std::to_string(kMinPenPoints));
  }
  const WriteOptions wo =
      plot_write_options(*placed, validated_write_options(args.plot), args.plot.dpi);
  // One layer's coverage and the composite (floats), the RGB image and its encoding.
  if (format == Format::kPng) check_png_preview(global, placed->drawing, wo, 22.0);
  write_layers(plotted, output, format, wo);
  char line[256];
  std::snprintf(line, sizeof line, "%zu pens, %d points, %.1f s -> %s", plotted.size(), total,
                seconds_since(start), output.c_str());
  summary(global, line);
  if (!args.evaluate) return;
  ColourEvalOptions eo;
  eo.point_count = total;
  const ColourReport c = evaluate_colour(drawn, image, targets, eo);
  for (const ColourSigmaReport& s : c.per_sigma) {
    std::snprintf(line, sizeof line,
                  "colour at sigma %.2f px: dE76 mean %.2f p95 %.2f, dE2000 mean %.2f p95 %.2f, "
                  "L* MAE %.2f",
                  s.sigma, s.mean_de76, s.p95_de76, s.mean_de2000, s.p95_de2000, s.lightness_mae);
    summary(global, line);
  }
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    std::snprintf(line, sizeof line, "pen %s: ink ratio %.3f", drawn[k].pen.name.c_str(),
                  c.ink_ratio[k]);
    summary(global, line);
  }
}

}  // namespace

Runner add_render_command(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand("render", "Photograph to line art: the whole pipeline");
  cmd->footer(
      "Pre-processing (the paper's squaring) is on by default for line styles and off for\n"
      "stipples. Line width (or dot size) is chosen so the drawing carries the ink of the\n"
      "original image, measured on the rasterised drawing (overlaps count once).\n"
      "Output format by extension: .svg .eps .pdf .png .hpgl .gcode\n\n"
      "Examples:\n"
      "  scribble render -o tsp.svg                          # built-in sample, TSP, 5000 points\n"
      "  scribble render photo.jpg -o v.png --style voronoi -n 3000 --contrast 8\n"
      "  scribble render photo.png -o mst.pdf --style mst -n 10000 --width 200\n"
      "  scribble render photo.jpg -o a4.svg --page a4 --pen-width 0.3   # n solved for the pen\n"
      "  scribble render photo.jpg -o plot.gcode --page a3 --landscape --style rd-loop");
  struct Args {
    std::string input, output, format;
    RenderArgs drawing;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("INPUT", args->input, "Input image (PNG, JPEG, PNM); default: built-in sample");
  cmd->add_option("-o,--output", args->output,
                  "Output file (.svg .eps .pdf .png .hpgl .gcode) or - (SVG)")
      ->required();
  cmd->add_option("--format", args->format,
                  "Output format instead of the extension's: svg, eps, pdf, png, hpgl, gcode "
                  "(for -o -, a device or a FIFO)");
  add_render_options(*cmd, args->drawing);
  return [cmd, args, &global] {
    if (!cmd->parsed()) return;
    const auto start = std::chrono::steady_clock::now();
    const PlotArgs& plot = args->drawing.plot;
    const Format format = !args->format.empty() ? format_for_extension(args->format, "--format")
                          : args->output == "-" ? Format::kSvg
                                                : format_for_path(args->output);  // fail early
    RenderOptions ro = render_options(args->drawing, format);
    ro.progress = progress_bar(global);
    const bool dots = style_info(ro.connect.style).family == StyleFamily::kDots;
    for (const std::string& w : plot_warnings(plot, format, dots)) summary(global, w);
    if (ro.plot.pen_width_mm > 0 && cmd->count("--points") > 0) {
      summary(global, "warning: --points is not used: --pen-width solves the point count");
    }
    const std::vector<Pen> pens = render_pens(args->drawing);
    if (!pens.empty()) {
      if (cmd->count("--tone-space") > 0) {
        summary(global, "warning: --tone-space is not used: colour is separated in linear light");
      }
      return render_in_colour(global, pens, ro, args->drawing, args->input, args->output, format);
    }
    const Image image = load_input(args->input, global);
    check_memory(global, image.width, image.height, ro.stipple.count);
    const RenderResult r = render(image, ro);
    const std::string plot_line = write_plot(r.plot, plot, args->output, format, global);
    char line[512];
    std::snprintf(line, sizeof line, "%s, %.1f s -> %s",
                  render_line("", r, ro, image, plot).c_str(), seconds_since(start),
                  args->output.c_str());
    summary(global, line);
    summary(global, plot_line);
    warn_if_degenerate(global, r, ro.ink.fixed_width > 0);
    if (args->drawing.evaluate) {
      const ToneReport t = evaluate_render(r, image);
      for (const SigmaReport& s : t.per_sigma) {
        std::snprintf(line, sizeof line,
                      "tone at sigma %.2f px: gamma %.3f, MAE %.4f, PSNR %.1f dB, SSIM %.4f, ink "
                      "ratio %.3f",
                      s.sigma, s.gamma, s.mae, s.psnr, s.ssim, t.ink_ratio);
        summary(global, line);
      }
    }
  };
}

}  // namespace scribble::cli
