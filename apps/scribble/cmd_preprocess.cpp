// scribble preprocess: the paper's tone pre-processing as an 8-bit grey PNG.
#include <cmath>

#include "cli.hpp"
#include "scribble/density.hpp"
#include "scribble/error.hpp"
#include "scribble/preprocess.hpp"

namespace scribble::cli {

void add_preprocess_options(CLI::App& cmd, PreprocessOptions& tone, std::string& contrast_text) {
  cmd.add_option("--contrast", contrast_text,
                 "Contrast K >= 1: darkness maps to [1, K] before the power, so the densest "
                 "pixel is at most K^E times the lightest; 'inf' (default) = no mapping");
  cmd.add_option("--exponent", tone.exponent, "Exponent E applied to the darkness (default 2)");
}

double parse_contrast(const std::string& text) {
  if (text.empty() || text == "inf" || text == "infinity") return INFINITY;
  try {
    std::size_t used = 0;
    const double k = std::stod(text, &used);
    if (used == text.size()) return k;
  } catch (const std::exception&) {
  }
  throw Error("--contrast", "not a number: '" + text + "'");
}

Runner add_preprocess_command(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand(
      "preprocess", "Apply the paper's tone pre-processing and write an 8-bit grey PNG");
  cmd->footer(
      "Computes p = ((1 + (K-1) d) / K)^E from darkness d (1 - linear(v) by default, 1 - v\n"
      "with --tone-space pixel) and writes the grey value whose darkness is p in the same\n"
      "tone space, quantised with Floyd-Steinberg error diffusion (serpentine).\n\n"
      "Examples:\n"
      "  scribble preprocess -o pre.png                   # built-in sample image\n"
      "  scribble preprocess photo.jpg -o pre.png --contrast 8\n"
      "  scribble preprocess photo.png -o - --no-dither > rounded.png");
  struct Args {
    std::string input, output, contrast, tone_space;
    PreprocessOptions tone;
    bool no_dither = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("INPUT", args->input, "Input image (PNG, JPEG, PNM); default: built-in sample");
  cmd->add_option("-o,--output", args->output, "Output PNG path, or - for stdout")->required();
  add_preprocess_options(*cmd, args->tone, args->contrast);
  cmd->add_flag("--no-dither", args->no_dither, "Round to 8 bits instead of error diffusion");
  add_tone_space_option(*cmd, args->tone_space, "; the output is encoded back the same way");
  return [cmd, args, &global] {
    if (!cmd->parsed()) return;
    args->tone.contrast = parse_contrast(args->contrast);
    args->tone.validate();
    const ToneSpace space = tone_space_flag(args->tone_space).value_or(kDefaultToneSpace);
    const Image image = load_input(args->input, global);
    check_memory(global, image.width, image.height, 0.0);
    const DensityMap pre = preprocess(darkness(image, space), args->tone);
    // quantize_grey8 writes 1 - d as the pixel value: the darkness d of pixel space.
    std::vector<double> as_pixel(pre.values().size());
    for (std::size_t i = 0; i < as_pixel.size(); ++i) {
      as_pixel[i] = 1.0 - grey_of_darkness(pre.values()[i], space);
    }
    const DensityMap out(pre.width(), pre.height(), std::move(as_pixel));
    write_grey_png(quantize_grey8(out, !args->no_dither), image.width, image.height, args->output);
    summary(global, "wrote " + args->output + " (" + std::to_string(image.width) + "x" +
                        std::to_string(image.height) + ")");
  };
}

}  // namespace scribble::cli
