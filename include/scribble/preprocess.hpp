// The paper's tone pre-processing (Ahmed 2015, "Analysis and Treatment"): a line rendering's
// local ink goes as sqrt(stipple density), so feed it the squared darkness.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "scribble/density.hpp"

namespace scribble {

struct PreprocessOptions {
  // Contrast K >= 1: darkness d maps to t = 1 + (K - 1) d in [1, K] before the power, so the
  // densest pixel is at most K^E times the lightest. Infinity (the default) means no mapping:
  // p = d^E, white stays white.
  double contrast = std::numeric_limits<double>::infinity();
  double exponent = 2.0;  // E > 0; 2 is the paper's value for every line style
  // Throws OptionError("contrast" / "exponent", ...) for values out of range or not finite.
  void validate() const;
};

// p = ((1 + (K - 1) d) / K)^E, or d^E for K = inf. Monotone in d, p(1) = 1.
double tone_map(double darkness, const PreprocessOptions& options);

// The pre-processed density, kept in floating point (no quantisation).
DensityMap preprocess(const DensityMap& darkness, const PreprocessOptions& options);

// Quantises a density map in [0, 1] to 8-bit grey values 255 (1 - p): Floyd-Steinberg error
// diffusion with a serpentine scan when `dither`, plain rounding otherwise.
std::vector<std::uint8_t> quantize_grey8(const DensityMap& density, bool dither);

}  // namespace scribble
