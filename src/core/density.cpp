// DensityMap prefix sums. Row prefix sums P (mass) and Q (x-moment) give any row span's mass
// and moment in O(1), at fractional bounds by adding the partial pixels; the summed-area table
// does the same for rectangles (bilinear in the fractional parts, exact for a pixel-constant
// density).
#include "scribble/density.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "scribble/error.hpp"
#include "scribble/names.hpp"

namespace scribble {

DensityMap::DensityMap(int width, int height, std::vector<double> values)
    : width_(width), height_(height), values_(std::move(values)) {
  if (width <= 0 || height <= 0 ||
      values_.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw Error("density", "size does not match its values");
  }
  const std::size_t w1 = static_cast<std::size_t>(width) + 1;
  p_.assign(static_cast<std::size_t>(height) * w1, 0.0);
  q_.assign(static_cast<std::size_t>(height) * w1, 0.0);
  sat_.assign((static_cast<std::size_t>(height) + 1) * w1, 0.0);
  for (int y = 0; y < height; ++y) {
    double p = 0.0, q = 0.0;
    double* prow = &p_[y * w1];
    double* qrow = &q_[y * w1];
    const double* above = &sat_[y * w1];
    double* srow = &sat_[(y + 1) * w1];
    for (int x = 0; x < width; ++x) {
      const double v = values_[index(x, y)];
      if (!(v >= 0.0) || !std::isfinite(v)) throw Error("density", "negative or non-finite value");
      max_ = std::max(max_, v);
      p += v;
      q += (x + 0.5) * v;
      prow[x + 1] = p;
      qrow[x + 1] = q;
      srow[x + 1] = above[x + 1] + p;
    }
  }
  total_ = sat_.back();
}

double DensityMap::prefix_p(int y, double x) const {
  if (x <= 0.0) return 0.0;
  if (x >= width_) return p_[y * (static_cast<std::size_t>(width_) + 1) + width_];
  const int i = static_cast<int>(x);
  const double f = x - i;
  return p_[y * (static_cast<std::size_t>(width_) + 1) + i] + f * values_[index(i, y)];
}

double DensityMap::prefix_q(int y, double x) const {
  if (x <= 0.0) return 0.0;
  if (x >= width_) return q_[y * (static_cast<std::size_t>(width_) + 1) + width_];
  const int i = static_cast<int>(x);
  const double f = x - i;
  // Partial pixel [i, x): integral of t dt = (x^2 - i^2) / 2 = f (i + f / 2).
  return q_[y * (static_cast<std::size_t>(width_) + 1) + i] +
         f * (i + 0.5 * f) * values_[index(i, y)];
}

double DensityMap::row_mass(int y, double a, double b) const {
  if (y < 0 || y >= height_ || !(b > a)) return 0.0;
  return prefix_p(y, b) - prefix_p(y, a);
}

double DensityMap::row_moment_x(int y, double a, double b) const {
  if (y < 0 || y >= height_ || !(b > a)) return 0.0;
  return prefix_q(y, b) - prefix_q(y, a);
}

double DensityMap::sat(double x, double y) const {
  x = std::clamp(x, 0.0, static_cast<double>(width_));
  y = std::clamp(y, 0.0, static_cast<double>(height_));
  const int i = std::min(static_cast<int>(x), width_ - 1);
  const int j = std::min(static_cast<int>(y), height_ - 1);
  const double fx = x - i, fy = y - j;
  // Exact for a pixel-constant density: full block + partial column + partial row + corner.
  return sat_int(i, j) + fx * (sat_int(i + 1, j) - sat_int(i, j)) +
         fy * (sat_int(i, j + 1) - sat_int(i, j)) + fx * fy * values_[index(i, j)];
}

double DensityMap::rect_mass(double x0, double y0, double x1, double y1) const {
  if (!(x1 > x0) || !(y1 > y0)) return 0.0;
  return sat(x1, y1) - sat(x0, y1) - sat(x1, y0) + sat(x0, y0);
}

double srgb_to_linear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

double linear_to_srgb(double v) {
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

namespace {
constexpr std::string_view kToneSpaceNames[] = {"pixel", "linear"};  // in ToneSpace's order
}  // namespace

std::string_view tone_space_name(ToneSpace space) {
  return kToneSpaceNames[static_cast<int>(space)];
}

ToneSpace parse_tone_space(std::string_view name) {
  if (same_name(name, kToneSpaceNames[0])) return ToneSpace::kPixel;
  if (same_name(name, kToneSpaceNames[1])) return ToneSpace::kLinear;
  const std::string hint = did_you_mean(name, kToneSpaceNames);
  throw OptionError("tone_space", "expected pixel or linear, got '" + std::string(name) + "'" +
                                      (hint.empty() ? "" : " (" + hint + ")"));
}

DensityMap darkness(const Image& image, ToneSpace space) {
  std::vector<double> d(image.grey.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double v = std::clamp(static_cast<double>(image.grey[i]), 0.0, 1.0);
    d[i] = 1.0 - (space == ToneSpace::kLinear ? srgb_to_linear(v) : v);
  }
  return DensityMap(image.width, image.height, std::move(d));
}

double grey_of_darkness(double d, ToneSpace space) {
  const double reflectance = 1.0 - std::clamp(d, 0.0, 1.0);
  return space == ToneSpace::kLinear ? linear_to_srgb(reflectance) : reflectance;
}

}  // namespace scribble
