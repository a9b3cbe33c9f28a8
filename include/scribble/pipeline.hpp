// The whole job: photograph -> pre-processing -> stipples -> connected drawing at equal ink.
#pragma once

#include <optional>
#include <string>

#include "scribble/connect.hpp"
#include "scribble/density.hpp"
#include "scribble/drawing.hpp"
#include "scribble/image.hpp"
#include "scribble/stipple.hpp"
#include "scribble/tone.hpp"

namespace scribble {

struct InkOptions {
  double target_ink = 0.0;   // pixel^2 the drawing must cover (the original image's sum d)
  double fixed_width = 0.0;  // > 0: use this line width / dot diameter and only report
  bool compensate = true;    // measure rasterised coverage and correct for overlaps
  int supersample = 4;       // of the coverage measurement
};

struct InkReport {
  double nominal_width = 0.0;  // sum d / L (lines) or the equal-area dot diameter (dots)
  double width = 0.0;          // the line width / dot diameter chosen
  double length = 0.0;         // total stroked length L, pixels
  std::size_t segments = 0;
  double nominal_ratio = 0.0;   // measured coverage / target ink at the nominal width
  double measured_ratio = 0.0;  // measured coverage / target ink at the chosen width
};

// Sets drawing.line_width (or dot_diameter for dots) so its ink equals `target_ink`:
// nominally w = ink / L (dots: n pi d^2 / 4 = ink); with `compensate`, then solves
// coverage(w) = ink on the rasterised drawing (coverage is monotone in w; secant steps).
// A drawing with no length and no dots is left unchanged.
InkReport apply_equal_ink(Drawing& drawing, const InkOptions& options);

struct RenderOptions {
  Style style = Style::kTsp;
  int count = 5000;                // stipple points
  std::optional<bool> preprocess;  // default: on for line styles, off for stipples
  ToneOptions tone;
  StippleOptions stipple;  // its count is overridden by `count`
  // The tsp style's (ConnectOptions): kicks_per_point * n kicks, time as a cap.
  TourOptions tour = ConnectOptions().tour;
  double line_width = 0.0;  // > 0 fixes the width (pixels) instead of equal ink
  // > 0: a pen of this width (pixels) is given, so the point count is solved instead: `count`
  // is the first guess, and measured coverage(n) = sum(d) is solved by secant steps on
  // log n (lines: coverage ~ sqrt(n); dots: ~ n), at most `pen_iterations` renders.
  double pen_width = 0.0;
  int pen_iterations = 5;
  // Tone calibration passes (0..10): after each render its tone is measured against the photo
  // (blurred at the point spacing), the tone curve inverted and the residual corrected
  // locally, and the image rendered again; the render closest to the photo is returned
  // (docs/pipeline.md). Each pass costs one more render; 0 is the paper's plain pipeline.
  int calibrate = 2;
  bool compensate = true;
  ProgressCallback progress;
  void validate() const;
};

struct RenderResult {
  Drawing drawing;
  StippleResult stipples;
  InkReport ink;
  double image_ink = 0.0;  // sum d of the original image
  bool preprocessed = false;
  int count = 0;  // points (or rectangles) used; solved when pen_width is set
};

RenderResult render(const Image& image, const RenderOptions& options);

// Rough peak memory (bytes) of render() or stipple() on a width x height image with `points`
// points: ~150 bytes per pixel (density maps, prefix sums, coverage, calibration fields;
// measured 141 on a 12-Mpixel render with calibration, 98 without) plus ~3 KiB per point
// (power diagram, cells, Newton system), measured on the benchmarks (docs/pipeline.md).
double estimate_memory(int width, int height, double points);

}  // namespace scribble
