// Colour evaluation: the multiply-model composite of the pens against the photo. Both are
// blurred per linear-light channel (the eye averages light, not encoded values), then each
// pixel's CIELAB difference is taken (CIE76 and CIEDE2000), its mean and 95th percentile.
#include "scribble/evaluate_colour.hpp"

#include <algorithm>
#include <cmath>

#include "scribble/error.hpp"
#include "scribble/evaluate.hpp"

namespace scribble {

void ColourEvalOptions::validate() const {
  for (double s : sigmas) {
    if (!(s >= 0.0 && s <= 1e4)) throw OptionError("sigmas", "must be 0..10000 pixels");
  }
  if (point_count < 0) throw OptionError("point_count", "must be >= 0");
  if (sigmas.empty() && point_count == 0) {
    throw OptionError("point_count", "is needed when no sigmas are given");
  }
  for (double f : spacing_factors) {
    if (!(f >= 0.0 && f <= 100.0)) throw OptionError("spacing_factors", "must be 0..100");
  }
  if (supersample < 1 || supersample > 16) throw OptionError("supersample", "must be 1..16");
}

namespace {

// The photo as linear-light channels, each a plane.
std::vector<std::vector<double>> linear_planes(const Image& photo) {
  std::vector<std::vector<double>> planes(3, std::vector<double>(photo.grey.size()));
  for (std::size_t i = 0; i < photo.grey.size(); ++i) {
    const Rgb c = pixel_colour(photo, i);
    planes[0][i] = srgb_to_linear(c.r);
    planes[1][i] = srgb_to_linear(c.g);
    planes[2][i] = srgb_to_linear(c.b);
  }
  return planes;
}

std::vector<std::vector<double>> raster_planes(const ColourRaster& c) {
  std::vector<std::vector<double>> planes(3, std::vector<double>(c.rgb.size() / 3));
  for (std::size_t i = 0; i < planes[0].size(); ++i)
    for (int ch = 0; ch < 3; ++ch) planes[ch][i] = c.rgb[3 * i + ch];
  return planes;
}

double percentile95(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(0.95 * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

ColourReport evaluate_colour(const std::vector<InkLayer>& layers, const Image& photo,
                             const std::vector<double>& target_ink,
                             const ColourEvalOptions& options) {
  options.validate();
  const int w = photo.width, h = photo.height;
  if (w <= 0 || h <= 0) throw Error("evaluate", "the photo is empty");
  if (layers.empty()) throw Error("evaluate", "no pen layers");
  const Drawing& frame = layers.front().drawing;
  if (!(frame.width > 0.0) || !(frame.height > 0.0) ||
      !(std::abs(frame.height * (w / frame.width) - h) <= 1.0)) {
    throw Error("evaluate", "the drawing's frame does not have the photo's aspect ratio");
  }
  RasterOptions raster;
  raster.scale = w / frame.width;
  raster.width = w;
  raster.height = h;
  raster.supersample = std::clamp(options.supersample, 1, std::max(1, 32767 / std::max(w, h)));
  const ColourRaster comp = composite(layers, raster);
  ColourReport report;
  report.width = w;
  report.height = h;
  report.ink = comp.ink;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const double t = k < target_ink.size() ? target_ink[k] : 0.0;
    report.ink_ratio.push_back(t > 0.0 ? comp.ink[k] / t : 0.0);
  }
  std::vector<double> sigmas = options.sigmas;
  if (sigmas.empty()) {
    report.spacing = std::sqrt(static_cast<double>(w) * h / options.point_count);
    for (double f : options.spacing_factors) sigmas.push_back(f * report.spacing);
  }
  const auto photo_planes = linear_planes(photo);
  const auto drawn_planes = raster_planes(comp);
  for (double sigma : sigmas) {
    std::vector<std::vector<double>> p(3), d(3);
    for (int ch = 0; ch < 3; ++ch) {
      p[ch] = gaussian_blur(photo_planes[ch], w, h, sigma);
      d[ch] = gaussian_blur(drawn_planes[ch], w, h, sigma);
    }
    std::vector<double> e76(p[0].size()), e2000(p[0].size());
    double l_sum = 0.0;
    for (std::size_t i = 0; i < e76.size(); ++i) {
      const Lab a = lab_from_linear({p[0][i], p[1][i], p[2][i]});
      const Lab b = lab_from_linear({d[0][i], d[1][i], d[2][i]});
      e76[i] = delta_e76(a, b);
      e2000[i] = delta_e2000(a, b);
      l_sum += std::abs(a.l - b.l);
    }
    ColourSigmaReport r;
    r.sigma = sigma;
    const double n = static_cast<double>(e76.size());
    for (std::size_t i = 0; i < e76.size(); ++i) {
      r.mean_de76 += e76[i] / n;
      r.mean_de2000 += e2000[i] / n;
    }
    r.p95_de76 = percentile95(std::move(e76));
    r.p95_de2000 = percentile95(std::move(e2000));
    r.lightness_mae = l_sum / n;
    report.per_sigma.push_back(r);
  }
  return report;
}

}  // namespace scribble
