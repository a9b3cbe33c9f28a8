// Tone evaluation (docs/evaluate.md; the tone law of Ahmed, "From Stippling to
// Scribbling", Bridges 2015, eq. 5). The drawing is rasterised as ink coverage by the shared
// Cairo rasteriser on the target's grid; coverage and target darkness are blurred by the same
// Gaussian (the eye's, and the plot's, low-pass) and compared: MAE, RMSE, PSNR, SSIM (Wang,
// Bovik, Sheikh & Simoncelli 2004, Gaussian window, C1 = (0.01)^2, C2 = (0.03)^2 on [0, 1]),
// the tone curve (mean rendered darkness per bin of blurred target darkness) and the tone
// exponent gamma: the power law r = e^b d^gamma fitted to the bins by pixel-weighted least
// squares in the darkness domain.
#include "scribble/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "evaluate/blur.hpp"
#include "scribble/chart.hpp"
#include "scribble/error.hpp"

namespace scribble {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

void EvalOptions::validate() const {
  if (sigmas.size() > 64) throw OptionError("sigmas", "at most 64 sigmas");
  for (double s : sigmas) {
    if (!std::isfinite(s) || s < 0.0 || s > 1e4) {
      throw OptionError("sigmas", "must be a number in [0, 10000] pixels, got " + num(s));
    }
  }
  if (point_count < 0) throw OptionError("point_count", "must be >= 0");
  if (spacing_factors.empty() || spacing_factors.size() > 64) {
    throw OptionError("spacing_factors", "need 1 to 64 factors");
  }
  for (double f : spacing_factors) {
    if (!std::isfinite(f) || f < 0.0 || f > 1e3)
      throw OptionError("spacing_factors", "out of range");
  }
  if (bins < 1 || bins > 1000) throw OptionError("bins", "must be in 1..1000");
  if (!(fit_floor > 0.0 && fit_floor < 1.0)) throw OptionError("fit_floor", "must be in (0, 1)");
  if (!(min_bin_fraction >= 0.0 && min_bin_fraction < 1.0)) {
    throw OptionError("min_bin_fraction", "must be in [0, 1)");
  }
  if (!(ssim_window_sigma > 0.0 && ssim_window_sigma <= 100.0)) {
    throw OptionError("ssim_window_sigma", "must be in (0, 100]");
  }
  if (supersample < 1 || supersample > 16) throw OptionError("supersample", "must be in 1..16");
  if (!(raster_work >= 0.0)) throw OptionError("raster_work", "must be >= 0");
  if (patch_inset < -1 || patch_inset > 100000)
    throw OptionError("patch_inset", "must be -1 or >= 0");
}

namespace {

using Plane = std::vector<double>;

double mean_ssim(const Plane& x, const Plane& y, int w, int h, double window) {
  constexpr double kC1 = 0.01 * 0.01;
  constexpr double kC2 = 0.03 * 0.03;
  const std::size_t n = x.size();
  Plane xx(n), yy(n), xy(n);
  for (std::size_t i = 0; i < n; ++i) {
    xx[i] = x[i] * x[i];
    yy[i] = y[i] * y[i];
    xy[i] = x[i] * y[i];
  }
  const Plane mx = detail::gaussian_blur(x, w, h, window);
  const Plane my = detail::gaussian_blur(y, w, h, window);
  xx = detail::gaussian_blur(xx, w, h, window);
  yy = detail::gaussian_blur(yy, w, h, window);
  xy = detail::gaussian_blur(xy, w, h, window);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double vx = std::max(0.0, xx[i] - mx[i] * mx[i]);
    const double vy = std::max(0.0, yy[i] - my[i] * my[i]);
    const double cxy = xy[i] - mx[i] * my[i];
    sum += ((2.0 * mx[i] * my[i] + kC1) * (2.0 * cxy + kC2)) /
           ((mx[i] * mx[i] + my[i] * my[i] + kC1) * (vx + vy + kC2));
  }
  return sum / static_cast<double>(n);
}

std::vector<ToneBin> tone_curve(const Plane& rendered, const Plane& target, int bins) {
  std::vector<ToneBin> curve(static_cast<std::size_t>(bins));
  std::vector<double> sum_t(curve.size(), 0.0), sum_r(curve.size(), 0.0);
  for (std::size_t i = 0; i < target.size(); ++i) {
    const double b = std::floor(target[i] * bins);
    const std::size_t k = static_cast<std::size_t>(std::clamp(b, 0.0, bins - 1.0));
    ++curve[k].count;
    sum_t[k] += target[i];
    sum_r[k] += rendered[i];
  }
  for (std::size_t k = 0; k < curve.size(); ++k) {
    ToneBin& bin = curve[k];
    bin.lo = static_cast<double>(k) / bins;
    bin.hi = static_cast<double>(k + 1) / bins;
    if (bin.count > 0) {
      bin.target_mean = sum_t[k] / static_cast<double>(bin.count);
      bin.rendered_mean = sum_r[k] / static_cast<double>(bin.count);
    }
  }
  return curve;
}

void fit_gamma(SigmaReport& report, std::size_t pixels, const EvalOptions& options) {
  const double min_count = std::max(1.0, options.min_bin_fraction * static_cast<double>(pixels));
  std::vector<double> ds, rs, ws;
  for (const ToneBin& bin : report.curve) {
    if (static_cast<double>(bin.count) < min_count) continue;
    ds.push_back(bin.target_mean);
    rs.push_back(bin.rendered_mean);
    ws.push_back(static_cast<double>(bin.count));
  }
  const ToneFit fit = fit_tone_law(ds, rs, options.fit_floor, ws);
  report.gamma = fit.gamma;
  report.gamma_offset = fit.offset;
  report.fit_r2 = fit.r2;
  report.fit_bins = fit.points;
}

std::vector<double> resolve_sigmas(const EvalOptions& options, int width, int height,
                                   ToneReport& report) {
  if (!options.sigmas.empty()) return options.sigmas;
  if (options.point_count <= 0) {
    throw OptionError("point_count", "no blur width: give sigmas or the point count n");
  }
  report.point_count = options.point_count;
  report.spacing = std::sqrt(static_cast<double>(width) * height / options.point_count);
  std::vector<double> sigmas;
  for (double f : options.spacing_factors) sigmas.push_back(std::min(1e4, f * report.spacing));
  return sigmas;
}

// The patches of the chart `target` must be (within 8-bit quantisation), or Error.
void measure_chart(const Coverage& coverage, const DensityMap& target, const EvalOptions& options,
                   ToneReport& report) {
  const int w = target.width(), h = target.height();
  const auto not_a_chart = [&] {
    return OptionError("patches", "the target is not a " + std::to_string(w) + "x" +
                                      std::to_string(h) + " patches chart (scribble chart --kind " +
                                      "patches)");
  };
  std::vector<ChartPatch> patches;
  try {
    patches = chart_patches(w, h);
  } catch (const Error&) {
    throw not_a_chart();
  }
  // The chart's darkness in either tone space; the patches are measured in the target's.
  const Image chart = make_chart(ChartKind::kPatches, w, h);
  auto matches = [&](ToneSpace space) {
    const DensityMap expected = darkness(chart, space);
    for (std::size_t i = 0; i < expected.values().size(); ++i) {
      if (std::abs(expected.values()[i] - target.values()[i]) > 0.6 / 255.0) return false;
    }
    return true;
  };
  if (!matches(ToneSpace::kPixel) && !matches(ToneSpace::kLinear)) throw not_a_chart();
  int inset = options.patch_inset;
  if (inset < 0) inset = report.spacing > 0.0 ? static_cast<int>(std::ceil(report.spacing)) : 2;
  report.patches = measure_patches(coverage, patches, inset);
  std::vector<double> ds, rs;
  for (const PatchTone& p : report.patches) {
    if (p.pixels == 0) continue;
    ds.push_back(p.target);
    rs.push_back(p.rendered);
  }
  report.patch_fit = fit_tone_law(ds, rs, options.fit_floor);
}

struct Pair {
  double x, r, w;
};

// For a fixed gamma the best scale is linear least squares: a = sum w r x^g / sum w x^2g.
double scale_for(const std::vector<Pair>& pairs, double gamma) {
  double num = 0.0, den = 0.0;
  for (const Pair& p : pairs) {
    const double xg = std::pow(p.x, gamma);
    num += p.w * p.r * xg;
    den += p.w * xg * xg;
  }
  return den > 0.0 ? num / den : 0.0;
}

double residual(const std::vector<Pair>& pairs, double gamma) {
  const double a = scale_for(pairs, gamma);
  double ss = 0.0;
  for (const Pair& p : pairs) {
    const double e = p.r - a * std::pow(p.x, gamma);
    ss += p.w * e * e;
  }
  return ss;
}

}  // namespace

ToneFit fit_tone_law(const std::vector<double>& target, const std::vector<double>& rendered,
                     double floor, const std::vector<double>& weights) {
  std::vector<Pair> pairs;
  double sw = 0.0, swr = 0.0, xmin = 2.0, xmax = 0.0;
  for (std::size_t i = 0; i < std::min(target.size(), rendered.size()); ++i) {
    const double w = i < weights.size() ? weights[i] : 1.0;
    if (!(target[i] >= floor) || !(target[i] > 0.0) || !(rendered[i] >= 0.0)) continue;
    if (!std::isfinite(target[i]) || !std::isfinite(rendered[i]) || !(w > 0.0)) continue;
    if (!std::isfinite(w)) continue;
    pairs.push_back({target[i], rendered[i], w});
    sw += w;
    swr += w * rendered[i];
    xmin = std::min(xmin, target[i]);
    xmax = std::max(xmax, target[i]);
  }
  ToneFit fit;
  fit.points = static_cast<int>(pairs.size());
  fit.gamma = fit.offset = fit.r2 = std::numeric_limits<double>::quiet_NaN();
  // One darkness only (no slope), or nothing rendered (no scale): nothing to fit.
  if (pairs.size() < 2 || !(xmax > xmin * (1.0 + 1e-9)) || !(swr > 0.0)) return fit;
  // Minimise over log gamma in [1/50, 50]: a grid, then golden section around its best.
  constexpr int kSteps = 400;
  const double lo = std::log(0.02), hi = std::log(50.0), step = (hi - lo) / kSteps;
  int best = 0;
  double best_ss = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= kSteps; ++k) {
    const double ss = residual(pairs, std::exp(lo + k * step));
    if (ss < best_ss) best_ss = ss, best = k;
  }
  double a = lo + std::max(0, best - 1) * step, b = lo + std::min(kSteps, best + 1) * step;
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - phi * (b - a), d = a + phi * (b - a);
  double fc = residual(pairs, std::exp(c)), fd = residual(pairs, std::exp(d));
  for (int it = 0; it < 60; ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - phi * (b - a);
      fc = residual(pairs, std::exp(c));
    } else {
      a = c, c = d, fc = fd;
      d = a + phi * (b - a);
      fd = residual(pairs, std::exp(d));
    }
  }
  fit.gamma = std::exp(0.5 * (a + b));
  const double scale = scale_for(pairs, fit.gamma);
  fit.offset = scale > 0.0 ? std::log(scale) : -std::numeric_limits<double>::infinity();
  const double mean = swr / sw;
  double ss_tot = 0.0;
  for (const Pair& p : pairs) ss_tot += p.w * (p.r - mean) * (p.r - mean);
  const double ss_res = residual(pairs, fit.gamma);
  fit.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 1.0;
  return fit;
}

Coverage rasterize_on_grid(const Drawing& drawing, int width, int height, int supersample) {
  RasterOptions raster;
  raster.supersample = supersample;
  return rasterize_on_grid(drawing, width, height, raster);
}

Coverage rasterize_on_grid(const Drawing& drawing, int width, int height,
                           const RasterOptions& options) {
  if (width <= 0 || height <= 0) throw Error("evaluate", "empty target grid");
  if (!(drawing.width > 0.0) || !(drawing.height > 0.0) || !std::isfinite(drawing.width) ||
      !std::isfinite(drawing.height)) {
    throw Error("evaluate", "the drawing has an empty frame");
  }
  // No copy of the drawing: the rasteriser scales it, and clips what lies far outside the
  // frame tile by tile (exact for round caps and joins).
  RasterOptions raster = options;
  raster.scale = width / drawing.width;
  raster.width = width;
  raster.height = height;
  if (!std::isfinite(drawing.line_width * raster.scale) ||
      !std::isfinite(drawing.dot_diameter * raster.scale)) {
    throw Error("evaluate", "line width or dot diameter is not finite");
  }
  // Big targets get fewer samples (Cairo's own anti-aliasing still resolves the edges).
  raster.supersample =
      std::clamp(options.supersample, 1, std::max(1, 32767 / std::max(width, height)));
  return rasterize(drawing, raster);
}

int estimate_point_count(const Drawing& drawing) {
  std::vector<Point> pts;
  for (const Polyline& line : drawing.lines)
    pts.insert(pts.end(), line.points.begin(), line.points.end());
  auto less = [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
  std::sort(pts.begin(), pts.end(), less);
  const auto end = std::unique(pts.begin(), pts.end());
  const std::size_t n = static_cast<std::size_t>(end - pts.begin()) + drawing.dots.size();
  return static_cast<int>(std::min<std::size_t>(n, std::numeric_limits<int>::max()));
}

ToneReport evaluate_coverage(const Coverage& coverage, const DensityMap& target,
                             const EvalOptions& options) {
  options.validate();
  const int w = target.width(), h = target.height();
  if (w <= 0 || h <= 0) throw Error("evaluate", "the target image is empty");
  if (coverage.width != w || coverage.height != h ||
      coverage.ink.size() != static_cast<std::size_t>(w) * h) {
    throw Error("evaluate", "coverage is " + std::to_string(coverage.width) + "x" +
                                std::to_string(coverage.height) + " but the target is " +
                                std::to_string(w) + "x" + std::to_string(h));
  }
  ToneReport report;
  report.width = w;
  report.height = h;
  const std::vector<double> sigmas = resolve_sigmas(options, w, h, report);
  const Plane& t = target.values();
  Plane c(coverage.ink.begin(), coverage.ink.end());
  for (double v : c) report.rendered_ink += v;
  report.target_ink = target.total();
  report.ink_ratio = report.target_ink > 0.0 ? report.rendered_ink / report.target_ink : 0.0;

  const double n = static_cast<double>(t.size());
  for (std::size_t s = 0; s < sigmas.size(); ++s) {
    report_progress(options.progress, "evaluate",
                    static_cast<double>(s) / static_cast<double>(sigmas.size()));
    SigmaReport r;
    r.sigma = sigmas[s];
    const Plane bc = detail::gaussian_blur(c, w, h, r.sigma);
    const Plane bt = detail::gaussian_blur(t, w, h, r.sigma);
    double abs_sum = 0.0, sq_sum = 0.0;
    for (std::size_t i = 0; i < bc.size(); ++i) {
      const double e = bc[i] - bt[i];
      abs_sum += std::abs(e);
      sq_sum += e * e;
    }
    r.mae = abs_sum / n;
    r.rmse = std::sqrt(sq_sum / n);
    r.psnr =
        sq_sum > 0.0 ? -10.0 * std::log10(sq_sum / n) : std::numeric_limits<double>::infinity();
    r.ssim = mean_ssim(bc, bt, w, h, options.ssim_window_sigma);
    r.curve = tone_curve(bc, bt, options.bins);
    fit_gamma(r, t.size(), options);
    report.per_sigma.push_back(std::move(r));
  }
  if (options.patches) measure_chart(coverage, target, options, report);
  report_progress(options.progress, "evaluate", 1.0);
  return report;
}

ToneReport evaluate(const Drawing& drawing, const DensityMap& target, const EvalOptions& options) {
  options.validate();
  const int w = target.width(), h = target.height();
  if (w <= 0 || h <= 0) throw Error("evaluate", "the target image is empty");
  if (!(drawing.width > 0.0) || !(drawing.height > 0.0)) {
    throw Error("evaluate", "the drawing has an empty frame");
  }
  const double scaled_height = drawing.height * (w / drawing.width);
  if (!(std::abs(scaled_height - h) <= 1.0)) {
    throw Error("evaluate", "the drawing's frame (" + num(drawing.width) + " x " +
                                num(drawing.height) + ") does not have the target's " +
                                "aspect ratio (" + std::to_string(w) + " x " + std::to_string(h) +
                                ")");
  }
  EvalOptions resolved = options;
  if (resolved.sigmas.empty() && resolved.point_count == 0) {
    resolved.point_count = estimate_point_count(drawing);
    if (resolved.point_count == 0) {
      throw Error("evaluate", "the drawing is empty: give sigmas to evaluate it");
    }
  }
  RasterOptions raster;
  raster.supersample = resolved.supersample;
  raster.max_work = resolved.raster_work;
  raster.progress = resolved.progress;
  const Coverage coverage = rasterize_on_grid(drawing, w, h, raster);
  return evaluate_coverage(coverage, target, resolved);
}

}  // namespace scribble
