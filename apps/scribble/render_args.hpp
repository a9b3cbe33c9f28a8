// The flags of `scribble render` that choose the drawing (all but INPUT, -o and --format) and
// the library options they give: the one mapping the CLI and the studio share (the studio turns
// its JSON options into these flags and parses them with the same code).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "plot_options.hpp"
#include "scribble/evaluate.hpp"
#include "scribble/image.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/write.hpp"

namespace scribble::cli {

// The flags as typed.
struct RenderArgs {
  std::string style = "tsp", method = "cccvt", contrast;
  std::string tone_space;      // --tone-space (empty: the default)
  std::string pens, pen_file;  // colour: --pens or --pen-file (empty: one black pen)
  RenderOptions render;
  bool preprocess = false, no_preprocess = false, no_compensate = false, evaluate = false;
  PlotArgs plot;
};

// Registers the drawing's flags (style, points, pre-processing, stippling, tour, ink,
// calibration, --evaluate, and the page, pen and plotter flags) on `cmd`.
void add_render_options(CLI::App& cmd, RenderArgs& args);

// The library's options for writing `format`, every value checked (the write options too):
// throws Error or OptionError naming the field. The progress callback is left unset.
RenderOptions render_options(const RenderArgs& args, Format format);

// The pens of --pens / --pen-file (checked: OptionError("pens") or Error(path, ...)); empty
// when neither is given (the grey pipeline, one black pen).
std::vector<Pen> render_pens(const RenderArgs& args);

// The tone of a render measured against its photo, as --evaluate reports it (sigmas at 1x and
// 2x the point spacing of the render's count).
ToneReport evaluate_render(const RenderResult& result, const Image& image,
                           const ProgressCallback& progress = {});

}  // namespace scribble::cli
