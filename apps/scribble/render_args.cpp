#include "render_args.hpp"

#include "cli.hpp"
#include "scribble/error.hpp"
#include "scribble/style.hpp"

namespace scribble::cli {

void add_render_options(CLI::App& cmd, RenderArgs& a) {
  cmd.add_option("--style", a.style, "Line style: " + style_list() + " (default tsp)");
  cmd.add_option(
      "-n,--points", a.render.stipple.count,
      "Number of stipple points (default " + std::to_string(RenderOptions{}.stipple.count) + ")");
  cmd.add_flag("--preprocess", a.preprocess, "Apply the paper's pre-processing");
  cmd.add_flag("--no-preprocess", a.no_preprocess, "Skip the pre-processing");
  add_preprocess_options(cmd, a.render.preprocessing, a.contrast);
  cmd.add_option("--method", a.method, "Stippling method: cccvt (default), wcvt, sample");
  cmd.add_option("--iterations", a.render.stipple.max_iterations,
                 "Stippling iterations limit (default " +
                     std::to_string(StippleOptions{}.max_iterations) + ")");
  add_seed_option(cmd, a.render.stipple.seed, "Random seed (default 1)");
  add_threads_option(cmd, a.render.stipple.threads);
  cmd.add_option("--kicks", a.render.connect.tour.max_kicks, "TSP: " + kicks_default_help());
  cmd.add_option("--time", a.render.connect.tour.time_limit, "TSP: " + tour_time_default_help());
  cmd.add_option("--line-width", a.render.ink.fixed_width,
                 "Fix the line width (pixels) instead of equal ink; the ink ratio is reported");
  cmd.add_flag("--no-compensate", a.no_compensate,
               "Use the nominal width sum(d)/L without correcting for overlaps");
  cmd.add_option("--calibrate", a.render.calibration.passes,
                 "Tone calibration passes: measure the rendering against the input, correct "
                 "the tone curve and the local error, render again (0..10, default 2; each "
                 "costs a render; 0 = the paper's plain pipeline)");
  cmd.add_flag("--evaluate", a.evaluate,
               "Also measure the tone against the input (gamma, MAE, SSIM at 1x and 2x the "
               "point spacing; see 'scribble evaluate')");
  cmd.add_option("--pens", a.pens,
                 "Colour: one layer per pen, separated in linear light: cmyk, cmy, or a list "
                 "of colours (#rrggbb, #rgb, names such as cyan, magenta, yellow, black, red, "
                 "blue); -n counts all pens' points (docs/colour.md)");
  cmd.add_option("--pen-file", a.pen_file,
                 "Colour: pens from a file, one 'name colour [width_mm]' per line (a width "
                 "solves that pen's count)");
  add_tone_space_option(cmd, a.tone_space, "; recorded in the SVG");
  add_plot_options(cmd, a.plot);
}

std::vector<Pen> render_pens(const RenderArgs& a) {
  if (!a.pens.empty() && !a.pen_file.empty()) {
    throw Error("--pens", "cannot be combined with --pen-file");
  }
  if (!a.pen_file.empty()) return read_pen_file(a.pen_file);
  if (!a.pens.empty()) return parse_pens(a.pens);
  return {};
}

RenderOptions render_options(const RenderArgs& a, Format format) {
  RenderOptions ro = a.render;
  if (a.preprocess && a.no_preprocess) {
    throw Error("--preprocess", "cannot be combined with --no-preprocess");
  }
  if (a.preprocess) ro.preprocess = true;
  if (a.no_preprocess) ro.preprocess = false;
  ro.connect.style = parse_style(a.style);
  ro.stipple.method = parse_stipple_method(a.method);
  ro.preprocessing.contrast = parse_contrast(a.contrast);
  ro.connect.tour.seed = ro.stipple.seed;
  ro.connect.tour.threads = ro.stipple.threads;
  ro.ink.compensate = !a.no_compensate;
  ro.tone_space = tone_space_flag(a.tone_space).value_or(ro.tone_space);
  ro.plot = plot_options(a.plot, format);
  ro.validate();
  validated_write_options(a.plot);
  render_pens(a);  // checked with the other flags, before any work
  return ro;
}

ToneReport evaluate_render(const RenderResult& r, const Image& image,
                           const ProgressCallback& progress) {
  EvalOptions eo;
  eo.point_count = r.count;
  eo.progress = progress;
  return evaluate(r.drawing, darkness(image, r.tone_space), eo);
}

}  // namespace scribble::cli
