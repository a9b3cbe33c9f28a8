// Ink-coverage rasteriser: the one rasteriser behind PNG output, equal-ink compensation and
// tone evaluation (potrace's lesson: image output and tests see the same pixels).
#pragma once

#include <vector>

#include "scribble/drawing.hpp"
#include "scribble/progress.hpp"

namespace scribble {

// Ink coverage in [0, 1] per pixel; overlaps saturate at 1.
struct Coverage {
  int width = 0;
  int height = 0;
  std::vector<float> ink;  // width * height
  double total() const;    // sum of coverage, pixel^2
};

// The default work budget of rasterize() (see RasterOptions::max_work): twice the predicted
// work of a 5M-vertex random walk over a 512 x 512 target at 4 x 4 samples (which takes about
// 20 s of Cairo time), 400 times a 10k-point TSP rendering.
inline constexpr double kDefaultRasterWork = 3e8;

struct RasterOptions {
  double scale = 1.0;   // output pixels per drawing unit
  int supersample = 4;  // s x s samples per output pixel (anti-aliasing on top)
  // Output grid in pixels; 0 = ceil(drawing.width * scale) (resp. height). Ink beyond the grid
  // is cut off.
  int width = 0;
  int height = 0;
  // Work budget, in units of Cairo work: per piece of stroke drawn in a region, the sample
  // rows it spans (4 times that when it crosses the region: crossing edges cost Cairo more)
  // plus its outline edges; 1 unit is about 0.1 us. The work is predicted from the drawing
  // before anything is drawn, and a prediction over the budget throws Error("raster", ...) at
  // once; while drawing, twice the budget is the hard limit. Regions that come out solid ink
  // skip the rest of their strokes and are not charged for them.
  double max_work = kDefaultRasterWork;
  // Tile side in samples (rounded down to whole output pixels, at least one). Each tile strokes
  // only what can reach it; results do not depend on it beyond anti-aliasing noise.
  int tile = 512;
  // Threads drawing bands of tiles at once (0 = one per core); the coverage does not depend
  // on it.
  int threads = 0;
  ProgressCallback progress;  // optional, stage "raster"; returning false cancels
};

// Renders with Cairo (anti-aliased, round caps/joins), supersampled and box-filtered, region by
// region (src/output/raster.cpp): memory is O(input + output), plus a few MB per Cairo call.
// Output size is ceil(drawing.width * scale) x ceil(drawing.height * scale) unless
// options.width/height say. Throws Error("raster", ...) for a raster over 10^9 pixels or 32767
// a side, a non-finite coordinate, a pen over 10^6 samples wide, work over the budget, or when
// memory runs out (Cairo's failures included).
Coverage rasterize(const Drawing& drawing, const RasterOptions& options = {});

}  // namespace scribble
