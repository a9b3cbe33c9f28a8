// Equal ink (Ahmed 2015): every rendering carries the ink of the input image. The nominal
// width w = sum(d) / L ignores that overlapping ink (joints, touching dots, dense dark areas)
// is lost on paper, so we rasterise and solve coverage(w) = sum(d) with secant steps on the
// monotone function coverage(w), bracketed so it cannot run away.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "scribble/error.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/raster.hpp"

namespace scribble {
namespace {

double coverage_at(Drawing& d, bool dots, double w, int supersample) {
  (dots ? d.dot_diameter : d.line_width) = w;
  RasterOptions ro;
  ro.supersample = supersample;
  return rasterize(d, ro).total();
}

}  // namespace

void InkOptions::validate() const {
  if (!(target_ink >= 0.0) || !std::isfinite(target_ink)) {
    throw OptionError("target_ink", "must be an area >= 0 in pixel^2");
  }
  if (!(fixed_width >= 0.0) || !std::isfinite(fixed_width)) {
    throw OptionError("fixed_width", "must be a positive number of pixels");
  }
  if (supersample < 1 || supersample > 16) throw OptionError("supersample", "must be in 1..16");
}

InkReport apply_equal_ink(Drawing& d, const InkOptions& o) {
  o.validate();
  InkReport r;
  r.length = total_length(d);
  r.segments = segment_count(d);
  const bool dots = d.lines.empty() && !d.dots.empty();
  if (!(o.target_ink > 0.0) || (!dots && !(r.length > 0.0)) || (dots && d.dots.empty())) {
    return r;
  }
  r.nominal_width = dots ? dot_diameter_for_count(o.target_ink, static_cast<double>(d.dots.size()))
                         : o.target_ink / r.length;
  const double area = d.width * d.height;
  const double target = std::min(o.target_ink, area);
  if (o.fixed_width > 0.0) {
    r.width = o.fixed_width;
    r.nominal_ratio = coverage_at(d, dots, r.nominal_width, o.supersample) / o.target_ink;
    r.measured_ratio = coverage_at(d, dots, r.width, o.supersample) / o.target_ink;
    return r;
  }
  const double c0 = coverage_at(d, dots, r.nominal_width, o.supersample);
  r.nominal_ratio = c0 / o.target_ink;
  r.width = r.nominal_width;
  r.measured_ratio = r.nominal_ratio;
  if (!o.compensate) return r;
  // Bracket [lo, hi] with coverage(lo) <= target <= coverage(hi), then secant inside it.
  double lo = 0.0, clo = 0.0, hi = r.nominal_width, chi = c0;
  while (chi < target * 0.999 && hi < 64.0 * r.nominal_width) {
    lo = hi, clo = chi;
    hi *= 1.5;
    chi = coverage_at(d, dots, hi, o.supersample);
  }
  double best = hi, cbest = chi;
  for (int iter = 0; iter < 12; ++iter) {
    if (std::abs(cbest - target) <= 1e-3 * target) break;
    double w = chi > clo ? lo + (target - clo) * (hi - lo) / (chi - clo) : 0.5 * (lo + hi);
    w = std::clamp(w, lo + 0.05 * (hi - lo), hi - 0.05 * (hi - lo));
    const double c = coverage_at(d, dots, w, o.supersample);
    if (c < target) {
      lo = w, clo = c;
    } else {
      hi = w, chi = c;
    }
    if (std::abs(c - target) < std::abs(cbest - target)) best = w, cbest = c;
  }
  if (std::abs(clo - target) < std::abs(cbest - target) && lo > 0) best = lo, cbest = clo;
  (dots ? d.dot_diameter : d.line_width) = best;
  r.width = best;
  r.measured_ratio = cbest / o.target_ink;
  return r;
}

}  // namespace scribble
