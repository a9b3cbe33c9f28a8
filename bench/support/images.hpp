// Test photographs at the sizes the benchmarks need.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "scribble/image.hpp"

namespace scribble::bench {

inline std::string shared_image(const std::string& name) {
  return std::string(SCRIBBLE_SHARED_DIR) + "/images/" + name;
}

// Bilinear resampling to width x height (pixel centres aligned; the aspect may change).
inline Image resized(const Image& in, int width, int height) {
  Image out;
  out.width = width;
  out.height = height;
  out.grey.resize(static_cast<std::size_t>(width) * height);
  const bool colour = in.rgb.size() == 3 * in.grey.size();
  if (colour) out.rgb.resize(3 * out.grey.size());
  auto coord = [](int i, int n_out, int n_in, int& i0, double& f) {
    const double s = std::clamp((i + 0.5) * n_in / n_out - 0.5, 0.0, n_in - 1.0);
    i0 = std::min(static_cast<int>(s), std::max(0, n_in - 2));
    f = n_in > 1 ? s - i0 : 0.0;
  };
  for (int y = 0; y < height; ++y) {
    int y0;
    double fy;
    coord(y, height, in.height, y0, fy);
    const int y1 = std::min(y0 + 1, in.height - 1);
    for (int x = 0; x < width; ++x) {
      int x0;
      double fx;
      coord(x, width, in.width, x0, fx);
      const int x1 = std::min(x0 + 1, in.width - 1);
      const std::size_t o = static_cast<std::size_t>(y) * width + x;
      out.grey[o] = static_cast<float>((1 - fy) * ((1 - fx) * in.at(x0, y0) + fx * in.at(x1, y0)) +
                                       fy * ((1 - fx) * in.at(x0, y1) + fx * in.at(x1, y1)));
      for (int c = 0; colour && c < 3; ++c) {
        auto at = [&](int xx, int yy) {
          return in.rgb[3 * (static_cast<std::size_t>(yy) * in.width + xx) + c];
        };
        out.rgb[3 * o + c] =
            static_cast<float>((1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x1, y0)) +
                               fy * ((1 - fx) * at(x0, y1) + fx * at(x1, y1)));
      }
    }
  }
  return out;
}

}  // namespace scribble::bench
