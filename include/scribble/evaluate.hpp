// Tone evaluation: how faithfully a drawing reproduces a target darkness (docs/evaluate.md).
// Render the drawing as ink coverage on the target's pixel grid, blur coverage and target
// with the same Gaussian, compare: ink ratio, MAE, PSNR, SSIM, tone curve, tone exponent.
// The charts it is measured on are in chart.hpp, the reader for scribble SVGs in svg_read.hpp.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "scribble/chart.hpp"
#include "scribble/density.hpp"
#include "scribble/drawing.hpp"
#include "scribble/image.hpp"
#include "scribble/progress.hpp"
#include "scribble/raster.hpp"

namespace scribble {

// A fit of the tone law r = e^b d^gamma (see fit_tone_law). gamma, offset and r2 are NaN when fewer
// than two distinct darknesses qualify.
struct ToneFit {
  double gamma = 0.0;
  double offset = 0.0;  // b
  double r2 = 0.0;
  int points = 0;  // pairs used
};

struct EvalOptions {
  // Blur widths (Gaussian standard deviations, target pixels, each >= 0; 0 = no blur). When
  // empty, sigmas are spacing_factors * h with the mean point spacing h = sqrt(W * H / n).
  std::vector<double> sigmas;
  // n for the spacing. 0 = unknown: evaluate() then counts the drawing's distinct vertices
  // plus its dots; evaluate_coverage() throws.
  int point_count = 0;
  std::vector<double> spacing_factors = {1.0, 2.0};  // used only when `sigmas` is empty
  int bins = 16;                    // tone-curve bins over target darkness [0, 1], >= 1
  double fit_floor = 0.05;          // the gamma fit skips bins whose mean target is below this
  double min_bin_fraction = 0.002;  // ... and bins holding fewer than this share of pixels
  double ssim_window_sigma = 1.5;   // SSIM's Gaussian window (Wang et al. 2004), pixels, > 0
  int supersample = 4;              // coverage rasteriser samples per pixel side, 1..16
  double raster_work = kDefaultRasterWork;  // the rasteriser's budget (RasterOptions::max_work)
  // The target is a patches chart (make_chart(kPatches, W, H)): also measure each patch,
  // trimmed by patch_inset pixels per side (-1 = ceil(h) when n is known, else 2), and fit
  // gamma to the 16 patches (ToneReport::patches, patch_fit). OptionError("patches", ...) if the
  // target is not that chart.
  bool patches = false;
  int patch_inset = -1;
  ProgressCallback progress;  // optional; returning false cancels (throws Cancelled)
  // Throws OptionError naming the field (sigmas, point_count, bins, ...) when out of range.
  void validate() const;
};

// One bin of the tone curve: pixels whose blurred target darkness falls in [lo, hi).
struct ToneBin {
  double lo = 0.0, hi = 0.0;
  std::size_t count = 0;       // pixels in the bin
  double target_mean = 0.0;    // mean blurred target darkness of those pixels (0 if empty)
  double rendered_mean = 0.0;  // mean blurred rendered darkness of the same pixels
};

// Everything measured at one blur width.
struct SigmaReport {
  double sigma = 0.0;  // pixels
  double mae = 0.0;    // mean |blur(coverage) - blur(target)|
  double rmse = 0.0;
  double psnr = 0.0;  // dB, peak 1; +infinity when the images are equal
  double ssim = 0.0;  // mean SSIM, C1 = 0.01^2, C2 = 0.03^2 on [0, 1] data
  std::vector<ToneBin> curve;
  // Pixel-weighted least-squares fit of r = e^b d^gamma over the bins that pass the filters.
  // NaN (and fit_bins < 2) when fewer than two distinct bins qualify.
  double gamma = 0.0;
  double gamma_offset = 0.0;  // b
  double fit_r2 = 0.0;        // coefficient of determination of that fit
  int fit_bins = 0;
};

struct ToneReport {
  int width = 0, height = 0;  // the target's pixel grid
  double target_ink = 0.0;    // sum of target darkness, pixel^2
  double rendered_ink = 0.0;  // sum of coverage (overlaps saturate at 1), pixel^2
  double ink_ratio = 0.0;     // rendered / target (independent of sigma); 0 if no target ink
  int point_count = 0;        // n used for the spacing (0 when sigmas were explicit)
  double spacing = 0.0;       // h = sqrt(W H / n), 0 when unknown
  std::vector<SigmaReport> per_sigma;  // in the order of the sigmas
  std::vector<PatchTone> patches;      // only with EvalOptions::patches (unblurred coverage)
  ToneFit patch_fit;                   // gamma over those patches (mean target >= fit_floor)
};

// Rasterises `drawing` as coverage on the target's grid and compares. The drawing's frame is
// scaled uniformly onto the target (scale = target.width / drawing.width; line width and dot
// diameter scale too). Throws Error("evaluate", ...) when the frame is empty or its aspect
// ratio differs from the target's by more than one pixel, or the target is empty, and
// Error("raster", ...) when rasterising it would exceed options.raster_work or memory.
ToneReport evaluate(const Drawing& drawing, const DensityMap& target, const EvalOptions& options);

// The same comparison for a given coverage raster. REQUIRES: same size as `target`
// (Error("evaluate", ...) otherwise). Cost O(W H (sigma + 6)) per sigma.
ToneReport evaluate_coverage(const Coverage& coverage, const DensityMap& target,
                             const EvalOptions& options);

// The coverage evaluate() compares: scribble::rasterize of `drawing` scaled onto a width x
// height grid (RasterOptions scale, width and height set from it), with `supersample` reduced to
// 32767 / max(width, height) when larger. Throws Error("evaluate", ...) for an empty grid or
// frame and Error("raster", ...) as rasterize() does (work budget, memory).
Coverage rasterize_on_grid(const Drawing& drawing, int width, int height, int supersample = 4);
Coverage rasterize_on_grid(const Drawing& drawing, int width, int height,
                           const RasterOptions& options);

// The blur evaluate() applies to both sides: Gaussian of `sigma` pixels on a width x height
// row-major image, borders renormalised (outside counts as missing, so flat stays flat).
// sigma <= 0 returns the input. REQUIRES: image.size() == width * height.
std::vector<double> gaussian_blur(const std::vector<double>& image, int width, int height,
                                  double sigma);

// Distinct vertices of all lines plus the dots: the default point count n of evaluate().
int estimate_point_count(const Drawing& drawing);

// Weighted least-squares fit of the power law r = e^b d^gamma to the pairs (target[i],
// rendered[i]) with target >= floor and rendered >= 0, in the darkness domain itself (not
// log-log, where a faint bin's few hundredths of stray ink would weigh as much as the whole
// mid-tone range): minimises sum w_i (r_i - e^b d_i^gamma)^2, gamma searched in [1/50, 50].
// `weights` (default all 1) are the pixel counts for tone-curve bins. The fit behind
// SigmaReport::gamma and patch_fit. gamma, offset and r2 (weighted, in the linear domain) are
// NaN when fewer than two distinct targets qualify or nothing was rendered.
ToneFit fit_tone_law(const std::vector<double>& target, const std::vector<double>& rendered,
                     double floor, const std::vector<double>& weights = {});

}  // namespace scribble
