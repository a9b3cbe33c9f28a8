// A studio job's work: render the photo as the request asks, measure its tone, and write the
// files the page shows and offers for download into the job's own folder (fixed names, never
// a client's path), with a JSON report of what was measured.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "cli.hpp"
#include "jobs.hpp"
#include "request.hpp"
#include "scribble/image.hpp"

namespace scribble::studio {

// What a done job leaves: its folder and its report. The folder goes with the outcome.
struct Outcome {
  std::string dir;
  std::string report;  // JSON, see docs/studio.md
  std::string stem;    // of the downloads' names: "scribble-tsp"
  Outcome() = default;
  Outcome(const Outcome&) = delete;
  Outcome& operator=(const Outcome&) = delete;
  ~Outcome();
};

// A file a done job serves: result.svg .pdf .png .hpgl .gcode (the plot, as `scribble render`
// writes it), preview.svg (the drawing on the photo's frame) and blur.png (the blurred photo
// beside the blurred drawing, as the tone is measured).
struct ResultFile {
  std::string_view name;
  std::string_view content_type;
  bool download;  // offered as an attachment
};
std::span<const ResultFile> result_files();
const ResultFile* find_result_file(std::string_view name);

struct JobInput {
  Image image;
  RenderRequest request;
  std::string dir;  // created by render_work's caller, empty; removed with the outcome
  cli::GlobalOptions global;
};

// The work of rendering `input` (jobs.hpp).
Work render_work(std::shared_ptr<JobInput> input);

}  // namespace scribble::studio
