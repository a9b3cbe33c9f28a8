// DensityMap: per-pixel ink density (darkness) with the prefix sums the geometric stages need.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "scribble/image.hpp"

namespace scribble {

// Pixel-constant density rho(x, y) >= 0 over [0, W) x [0, H). Built once, immutable.
//  - row prefix sums     P(y, i) = sum_{k < i} rho(k, y)             (mass of a row span)
//                        Q(y, i) = sum_{k < i} (k + 1/2) rho(k, y)   (its x-moment)
//  - summed-area table   S(i, j) = sum_{x < i, y < j} rho             (mass of a rectangle)
// All integrals are exact for the pixel-constant density, at fractional bounds too.
class DensityMap {
 public:
  DensityMap() = default;
  // REQUIRES: values.size() == width * height, every value finite and >= 0.
  DensityMap(int width, int height, std::vector<double> values);

  int width() const { return width_; }
  int height() const { return height_; }
  double at(int x, int y) const { return values_[index(x, y)]; }
  const std::vector<double>& values() const { return values_; }
  double total() const { return total_; }  // integral over the whole image
  double max_value() const { return max_; }

  // Integral of rho over row y (integer row, full pixel height) from x = a to x = b,
  // a <= b, clamped to [0, W). Exact for fractional a, b.
  double row_mass(int y, double a, double b) const;
  // Integral of x * rho over the same span (x-moment).
  double row_moment_x(int y, double a, double b) const;
  // Integral of rho over the rectangle [x0, x1) x [y0, y1), fractional bounds, clamped.
  double rect_mass(double x0, double y0, double x1, double y1) const;

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  double prefix_p(int y, double x) const;  // integral of rho over [0, x) on row y
  double prefix_q(int y, double x) const;  // integral of t * rho(t) over [0, x) on row y
  double sat(double x, double y) const;    // integral over [0, x) x [0, y)
  double sat_int(int i, int j) const {
    return sat_[static_cast<std::size_t>(j) * (width_ + 1) + i];
  }

  int width_ = 0;
  int height_ = 0;
  double total_ = 0.0;
  double max_ = 0.0;
  std::vector<double> values_;
  std::vector<double> p_;    // height * (width + 1)
  std::vector<double> q_;    // height * (width + 1)
  std::vector<double> sat_;  // (height + 1) * (width + 1)
};

// How a pixel value becomes darkness (docs/colour.md, "Tone space"): kPixel takes the stored
// (gamma-encoded) value as reflectance, d = 1 - v (the paper's rule); kLinear decodes it
// first, d = 1 - srgb_to_linear(v), so the drawing reflects the light the photo shows (sRGB
// 128 -> 78 % ink instead of 50 %). The default is kLinear: measured in CIELAB lightness
// against the photo it is 5-10x closer (docs/colour.md has the table).
enum class ToneSpace { kPixel, kLinear };
constexpr ToneSpace kDefaultToneSpace = ToneSpace::kLinear;
// "pixel" or "linear" (any case); OptionError("tone_space", ...) with did-you-mean otherwise.
ToneSpace parse_tone_space(std::string_view name);
std::string_view tone_space_name(ToneSpace space);

// Darkness of every pixel in `space` (0 = white, no ink; 1 = black).
DensityMap darkness(const Image& image, ToneSpace space = kDefaultToneSpace);
// The grey pixel value (0 = black .. 1 = white) whose darkness in `space` is d, d in [0, 1].
double grey_of_darkness(double d, ToneSpace space);

}  // namespace scribble
