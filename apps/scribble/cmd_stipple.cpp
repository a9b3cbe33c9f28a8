// scribble stipple: equal-ink stipples of an image (capacity-constrained CVT by default), as a
// point file (.txt) or as dots of one size whose total area is the ink of the original image.
#include <chrono>
#include <cstdio>

#include "cli.hpp"
#include "scribble/density.hpp"
#include "scribble/drawing.hpp"
#include "scribble/error.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/points.hpp"
#include "scribble/preprocess.hpp"
#include "scribble/stipple.hpp"
#include "scribble/tsp.hpp"
#include "scribble/write.hpp"

namespace scribble::cli {

Runner add_stipple_command(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand("stipple", "Place equal-ink stipples over an image");
  cmd->footer(
      "Methods: cccvt (default) gives every point's cell the same ink (capacity-constrained\n"
      "CVT on power diagrams, de Goes et al. 2012); wcvt is weighted Lloyd (Secord 2002);\n"
      "sample is the density-proportional random start of both.\n"
      "Pre-processing is OFF by default (--no-preprocess): stipples meant to be looked at as\n"
      "dots need the plain darkness. Use --preprocess (squares the darkness, the paper's\n"
      "treatment) for stipples that will be connected into lines.\n"
      "OUT by extension: .txt = one 'x y' per line in input pixels with a\n"
      "'# scribble points W H INK' header (INK = ink of the original image), also for -o -\n"
      "(stdout); .svg .eps .pdf .png = filled dots of one size, total dot area = ink of the\n"
      "original image.\n\n"
      "Examples:\n"
      "  scribble stipple -o dots.svg -n 10000        # built-in sample image\n"
      "  scribble stipple photo.jpg -o pts.txt -n 20000 --preprocess --contrast 8\n"
      "  scribble stipple photo.png -o dots.pdf --dot-diameter 1.5 --method wcvt\n"
      "  scribble stipple -o stipples.tsp -n 5000    # a TSPLIB instance (pixels x 100)\n"
      "  scribble stipple photo.png -o - -n 5000 --preprocess | scribble connect --style tsp -o "
      "tsp.svg");
  struct Args {
    std::string input, output, method = "cccvt", contrast, tone_space;
    PreprocessOptions tone;
    bool preprocess = false;
    int count = StippleOptions{}.count;
    int iterations = -1;
    double dot_diameter = 0.0;
    std::uint64_t seed = 1;
    int threads = 0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("INPUT", args->input, "Input image (PNG, JPEG, PNM); default: built-in sample");
  cmd->add_option(
         "-o,--output", args->output,
         "Output: .txt points, .tsp (TSPLIB, for TSP solvers), or .svg .eps .pdf .png dots")
      ->required();
  auto* count = cmd->add_option("-n,--points", args->count,
                                "Number of points (default " + std::to_string(args->count) + ")");
  cmd->add_option("--dot-diameter", args->dot_diameter,
                  "Dot diameter in input pixels; sets -n by equal ink (n pi D^2 / 4 = ink)")
      ->excludes(count);
  cmd->add_option("--method", args->method, "cccvt (default), wcvt or sample");
  cmd->add_flag("--preprocess,!--no-preprocess", args->preprocess,
                "Apply the paper's tone pre-processing first (default: --no-preprocess)");
  add_preprocess_options(*cmd, args->tone, args->contrast);
  cmd->add_option(
      "--iterations", args->iterations,
      "Lloyd iterations (default " + std::to_string(StippleOptions{}.max_iterations) + ")");
  add_seed_option(*cmd, args->seed, "Random seed (default 1)");
  add_threads_option(*cmd, args->threads);
  add_tone_space_option(*cmd, args->tone_space, "");
  return [cmd, args, &global] {
    if (!cmd->parsed()) return;
    const auto start = std::chrono::steady_clock::now();
    StippleOptions so;
    so.method = parse_stipple_method(args->method);
    so.seed = args->seed;
    so.threads = args->threads;
    if (args->iterations >= 0) so.max_iterations = args->iterations;
    args->tone.contrast = parse_contrast(args->contrast);
    args->tone.validate();
    const ToneSpace space = tone_space_flag(args->tone_space).value_or(kDefaultToneSpace);
    // "-" writes the point format to stdout (for piping into `scribble connect`).
    const std::string ext = args->output == "-" ? "txt" : extension_of(args->output);
    if (ext != "txt" && ext != "tsp") {  // fail before any work
      try {
        format_for_path(args->output);
      } catch (const Error&) {
        throw Error(args->output,
                    "unknown output format (use .txt or .tsp points, or .svg, "
                    ".eps, .pdf or .png dots)");
      }
    }

    const Image image = load_input(args->input, global);
    const DensityMap original = darkness(image, space);
    const double ink = original.total();
    if (!(ink > 0.0)) {
      throw Error(args->input.empty() ? "sample image" : args->input,
                  "no ink to stipple: the image is white everywhere");
    }
    const DensityMap density = args->preprocess ? preprocess(original, args->tone) : original;
    so.count = cmd->count("--dot-diameter") > 0 ? count_for_dot_diameter(ink, args->dot_diameter)
                                                : args->count;
    check_memory(global, image.width, image.height, so.count);
    so.progress = progress_bar(global);
    so.validate();
    const StippleResult r = stipple(density, so);

    if (ext == "tsp") {
      // TSPLIB rounds each distance to an integer: hundredths of a pixel keep the tour's shape.
      constexpr double kTsplibScale = 100.0;
      TsplibProblem problem;
      problem.name = "scribble-stipples";
      for (const Point& p : r.points)
        problem.points.push_back({p.x * kTsplibScale, p.y * kTsplibScale});
      write_tsplib_problem(args->output, problem,
                           "stipples of a " + std::to_string(image.width) + "x" +
                               std::to_string(image.height) + " image, pixel coordinates x 100");
    } else if (ext == "txt") {
      PointSet set;
      set.width = image.width;
      set.height = image.height;
      set.points = r.points;
      set.image_ink = ink;
      write_points_file(set, args->output);
    } else {
      Drawing d;
      d.width = image.width;
      d.height = image.height;
      d.dots = r.points;
      // Equal ink as render sizes dots: measured coverage (overlaps count once) = the image's.
      InkOptions io;
      io.target_ink = ink;
      if (cmd->count("--dot-diameter") > 0) io.fixed_width = args->dot_diameter;
      apply_equal_ink(d, io);
      WriteOptions wo;
      wo.tone_space = space;
      write_drawing(d, args->output, wo);
    }
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s: %zu points, %d iterations, capacity spread %.2g (max/mean %.4f, "
                  "Voronoi %.2g), %.2f s",
                  std::string(stipple_method_name(so.method)).c_str(), r.points.size(),
                  r.iterations, r.capacity_spread, r.capacity_max, r.voronoi_spread,
                  seconds_since(start));
    summary(global, line);
  };
}

}  // namespace scribble::cli
