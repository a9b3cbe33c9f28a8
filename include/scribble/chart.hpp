// Synthetic test charts for measuring the tone law (docs/evaluate.md), and the tone of a chart's
// patches in a rendering.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "scribble/image.hpp"
#include "scribble/raster.hpp"

namespace scribble {

// The tone of one patch of a patches chart: its darkness and the mean coverage inside it.
// A patch with no pixels left after the inset has pixels = 0 and rendered = 0.
struct PatchTone {
  double target = 0.0;
  double rendered = 0.0;
  std::size_t pixels = 0;
};

enum class ChartKind {
  kRamp,     // darkness rises linearly left to right: d = (x + 1/2) / W at pixel column x
  kPatches,  // 4 x 4 flat patches, darkness 0.05, 0.11, ..., 0.95 row by row, on white
};

// "ramp" | "patches"; throws OptionError("kind", ...) otherwise.
ChartKind parse_chart_kind(std::string_view name);
std::string_view chart_kind_name(ChartKind kind);

// A patch of the patches chart: pixels [x0, x1) x [y0, y1) all at `darkness`.
struct ChartPatch {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double darkness = 0.0;
};

// The 16 patches of a width x height patches chart. Margins and gaps (white) are 1/24 of the
// smaller side, at least 1 pixel; a side too small for 4 patches of at least 1 pixel throws
// Error("chart", ...).
std::vector<ChartPatch> chart_patches(int width, int height);

// Mean coverage inside each patch, inset by `inset` pixels on every side to keep clear of the
// edges, where a blur or a drawing's connections mix neighbouring tones.
std::vector<PatchTone> measure_patches(const Coverage& coverage,
                                       const std::vector<ChartPatch>& patches, int inset);

// A synthetic test image (grey = 1 - darkness). Sides 1..32768 and at most kDefaultMaxPixels
// pixels, else OptionError("width" / "height", ...).
Image make_chart(ChartKind kind, int width, int height);

}  // namespace scribble
