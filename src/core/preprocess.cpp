// The paper's pre-processing: contrast map to [1, K], power E (= 2: squaring), rescale to
// [0, 1]; and 8-bit export with Floyd-Steinberg error diffusion (serpentine), without which
// light tones round to white (10/255 squared is 0.4/255).
#include "scribble/preprocess.hpp"

#include <algorithm>
#include <cmath>

#include "scribble/error.hpp"

namespace scribble {

void PreprocessOptions::validate() const {
  if (std::isnan(contrast) || contrast < 1.0) {
    throw OptionError("contrast", "must be at least 1 (or inf), got " + std::to_string(contrast));
  }
  if (!std::isfinite(exponent) || exponent <= 0.0 || exponent > 16.0) {
    throw OptionError("exponent", "must be in (0, 16], got " + std::to_string(exponent));
  }
}

double tone_map(double d, const PreprocessOptions& o) {
  d = std::clamp(d, 0.0, 1.0);
  const double t = std::isinf(o.contrast) ? d : (1.0 + (o.contrast - 1.0) * d) / o.contrast;
  return std::pow(t, o.exponent);
}

DensityMap preprocess(const DensityMap& dark, const PreprocessOptions& options) {
  options.validate();
  std::vector<double> p(dark.values().size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = tone_map(dark.values()[i], options);
  return DensityMap(dark.width(), dark.height(), std::move(p));
}

std::vector<std::uint8_t> quantize_grey8(const DensityMap& density, bool dither) {
  const int w = density.width(), h = density.height();
  std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h);
  if (!dither) {
    for (std::size_t i = 0; i < out.size(); ++i) {
      const double v = std::clamp(density.values()[i], 0.0, 1.0) * 255.0;
      out[i] = static_cast<std::uint8_t>(255 - static_cast<int>(std::lround(v)));
    }
    return out;
  }
  // Work in ink levels 0..255; two rows of accumulated error.
  std::vector<double> cur(static_cast<std::size_t>(w) + 2, 0.0), next(cur.size(), 0.0);
  for (int y = 0; y < h; ++y) {
    const bool ltr = (y % 2 == 0);
    for (int k = 0; k < w; ++k) {
      const int x = ltr ? k : w - 1 - k;
      const double want = std::clamp(density.at(x, y), 0.0, 1.0) * 255.0 + cur[x + 1];
      const int level = static_cast<int>(std::clamp(std::lround(want), 0L, 255L));
      out[static_cast<std::size_t>(y) * w + x] = static_cast<std::uint8_t>(255 - level);
      const double err = want - level;
      const int fwd = ltr ? 1 : -1;  // direction of the scan
      cur[x + 1 + fwd] += err * 7.0 / 16.0;
      next[x + 1 - fwd] += err * 3.0 / 16.0;
      next[x + 1] += err * 5.0 / 16.0;
      next[x + 1 + fwd] += err * 1.0 / 16.0;
    }
    std::swap(cur, next);
    std::fill(next.begin(), next.end(), 0.0);
  }
  return out;
}

}  // namespace scribble
