// The whole job: photograph -> pre-processing -> stipples -> connected drawing at equal ink.
#pragma once

#include <optional>
#include <string>

#include "scribble/colour.hpp"
#include "scribble/connect.hpp"
#include "scribble/density.hpp"
#include "scribble/drawing.hpp"
#include "scribble/image.hpp"
#include "scribble/plot.hpp"
#include "scribble/preprocess.hpp"
#include "scribble/stipple.hpp"

namespace scribble {

struct InkOptions {
  double target_ink = 0.0;   // pixel^2 the drawing must cover (render(): the image's sum d)
  double fixed_width = 0.0;  // > 0: use this line width / dot diameter and only report
  bool compensate = true;    // measure rasterised coverage and correct for overlaps
  int supersample = 4;       // of the coverage measurement, 1..16
  // Throws OptionError naming the field for values out of range or not finite.
  void validate() const;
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

// The pipeline's own loops around the stages.
struct CalibrationOptions {
  // Tone calibration passes (0..10): after each render its tone is measured against the photo
  // (blurred at the point spacing), the tone curve inverted and the residual corrected
  // locally, and the image rendered again; the render closest to the photo is returned
  // (docs/pipeline.md). Each pass costs one more render; 0 is the paper's plain pipeline.
  // With many points (coarse to fine) the passes run on a reduced problem and one more on a
  // full-size preview, and the full-size render that follows is returned.
  int passes = 2;
  // With a pen (PlotOptions::pen_width_mm > 0) the point count is solved instead of given:
  // stipple.count is the first guess, and measured coverage(n) = sum(d) is solved by secant
  // steps on log n (StyleInfo::ink_exponent), at most `pen_iterations` renders (1..20).
  int pen_iterations = 5;
  void validate() const;
};

// The whole job's options: each stage's own, composed. render() resolves what depends on
// another stage once (the pre-processing default, the Voronoi balance by style, the ink target,
// the pen in pixels, the progress callback) and leaves everything else as given.
struct RenderOptions {
  // The paper's pre-processing; unset: the style's default (StyleInfo::preprocess).
  std::optional<bool> preprocess;
  PreprocessOptions preprocessing;
  // stipple.count: the points (with a pen, the first guess); 5000 for a whole render.
  // stipple.balance_passes applies to the styles with StyleInfo::voronoi_balance; the others
  // are stippled without the Voronoi balance.
  StippleOptions stipple = [] {
    StippleOptions o;
    o.count = 5000;
    return o;
  }();
  // connect.style is the drawing's style, density-division styles included (those divide the
  // density instead of connecting stipples); connect.tour is the tsp style's solver.
  ConnectOptions connect;
  InkOptions ink;  // target_ink is set by render() (the image's ink)
  // Placement on the page; plot.pen_width_mm > 0 gives a real pen, so the count is solved.
  PlotOptions plot;
  CalibrationOptions calibration;
  // How pixel values become the darkness drawn (density.hpp; docs/colour.md, "Tone space").
  ToneSpace tone_space = kDefaultToneSpace;
  // Set: replaces the stages' own callbacks. Render k of N reports its stages as "stipple k/N"
  // ("coarse" for the reduced problem, "estimate" for the pen's first guess, "preview" for the
  // full-size render that is only measured, "tour final" for the kept render's tour, and
  // "stipple final" when coarse to fine stipples the kept render after its preview), with
  // Progress::job the whole job's fraction and Progress::points the render's count. With tsp, the
  // renders that are only measured use tours without kicks.
  ProgressCallback progress;
  // Checks every stage's options (OptionError naming the field, as each stage's validate()).
  void validate() const;
};

struct RenderResult {
  Drawing drawing;
  StippleResult stipples;
  InkReport ink;
  double image_ink = 0.0;                    // sum d of the original image
  ToneSpace tone_space = kDefaultToneSpace;  // of d: measure against darkness(image, tone_space)
  bool preprocessed = false;
  int count = 0;    // points (or rectangles) used; solved with a pen
  PlotResult plot;  // `drawing` placed on the page and its strokes ordered, as it is written
};

RenderResult render(const Image& image, const RenderOptions& options);

// A colour render's pens and how their coverage is found (docs/colour.md).
struct ColourOptions {
  std::vector<Pen> pens;  // 1..kMaxPens, each one layer
  SeparationOptions separation;
  void validate() const;  // OptionError("pens", ...) or as SeparationOptions::validate
};

// One pen's layer of a colour render.
struct PenRender {
  Pen pen;
  double target_ink = 0.0;  // sum of the pen's coverage map, pixel^2
  bool drawn = false;       // false: the pen has (almost) no ink here and its layer is empty
  RenderResult render;      // the grey pipeline on the pen's coverage (when drawn)
};

struct ColourRenderResult {
  Separation separation;
  std::vector<PenRender> pens;  // in the order of ColourOptions::pens
};

// Separates `image` (its rgb; a grey image is neutral) into one coverage map per pen and
// renders each with render() (coverage is linear already: options.tone_space is not used):
// options.stipple.count is shared among the pens by their ink (a pen's width, Pen::width_mm, else
// options.plot.pen_width_mm, solves its count instead), equal ink and the calibration passes hold
// per pen, and pen k uses seed + k * 7919 for stipples and tour, so the layers' nets do not align.
// Nets (point-graph styles but tsp) with a free line width then drop the segments over their
// pen's near-zero coverage and solve equal ink again (docs/colour.md). A pen with under 1/2000 of
// the ink, or fewer than kMinPenPoints points, is not drawn. Throws as render() and
// ColourOptions::validate; Error("image", ...) when no pen has ink. Progress: each pen's render
// reports as render() does, its stage prefixed "<pen name> ", its job fraction scaled into the
// whole job's.
ColourRenderResult render_colour(const Image& image, const ColourOptions& colour,
                                 const RenderOptions& options);
constexpr int kMinPenPoints = 16;

// Rough peak memory (bytes) of render() or stipple() on a width x height image with `points`
// points: ~150 bytes per pixel (density maps, prefix sums, coverage, calibration fields;
// measured 141 on a 12-Mpixel render with calibration, 98 without) plus ~3 KiB per point
// (power diagram, cells, Newton system), measured on the benchmarks (docs/pipeline.md).
double estimate_memory(int width, int height, double points);

}  // namespace scribble
