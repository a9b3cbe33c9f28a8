// render(): the paper's pipeline in one call. The density used for stippling is the
// pre-processed one (line styles) but the ink budget is always the original image's.
// Optional tone calibration (ours): equal ink fixes the total, but overlaps where lines crowd
// (dark areas), bridges across small light areas and the pen's width bend the local tone.
// Each pass measures the blurred coverage against the blurred photo, inverts the tone curve
// and corrects the residual locally in the stippling density (a closed loop at the scale of
// the point spacing), then renders again; the closest render is returned.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "pipeline/job_progress.hpp"
#include "pipeline/tone_curve.hpp"
#include "scribble/error.hpp"
#include "scribble/evaluate.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/rd.hpp"

namespace scribble {
void CalibrationOptions::validate() const {
  if (passes < 0 || passes > 10) throw OptionError("passes", "must be 0..10 passes");
  if (pen_iterations < 1 || pen_iterations > 20) {
    throw OptionError("pen_iterations", "must be 1..20");
  }
}

void RenderOptions::validate() const {
  preprocessing.validate();
  stipple.validate();
  connect.validate();
  ink.validate();
  plot.validate();
  calibration.validate();
  if (ink.fixed_width > 0.0 && plot.pen_width_mm > 0.0) {
    throw OptionError("fixed_width", "cannot be combined with a pen width");
  }
}

namespace {

using detail::corrected;
using detail::identity_lut;
using detail::Lut;
using detail::update_lut;

// ---- Tone calibration -----------------------------------------------------------------------
// Two corrections, both measured on the last render against the photo:
// 1. global: the tone curve (coverage and photo blurred at the point spacing h, in bins of
//    photo darkness) is inverted into a monotone curve d -> g(d) applied to the darkness
//    before pre-processing, like a printer's linearisation (tone_curve.hpp);
// 2. local: what the curve cannot fix, such as overlaps where lines crowd or bridges across
//    a small light area, is corrected by multiplying the stippling density by the residual
//    ratio (target / rendered) at each pixel (blurred at 2h), divided by the mean ratio of
//    its tone bin (the curve takes care of that part). Lines lay down ink ~ sqrt(density)
//    (the paper's eq. 5; rectangle perimeters too), dots ~ density, so the ratio is raised to
//    2 resp. 1, damped, and clamped per pass, because stipples move and overlaps saturate.
constexpr double kDamping = 0.75;
constexpr double kMaxStep = 2.0;     // per pass the local factor moves by at most 2x either way
constexpr double kFloor = 0.01;      // darkness added to both sides, so white stays defined
constexpr double kLocalSigma = 2.0;  // in point spacings
constexpr int kCurveBins = 32;

struct Calibration {
  Lut lut = identity_lut();
  std::vector<double> local;  // per pixel, multiplies the stippling density (empty = 1)
};

double spacing(const DensityMap& dark, int count) {
  return std::sqrt(static_cast<double>(dark.width()) * dark.height() / std::max(1, count));
}

// The calibration works on a grid coarser by an integer factor f, so that the point spacing
// is still >= kGridSpacing cells: the blurs are >= h wide anyway, and on a 12-Mpixel photo the
// full-resolution blurs would cost far more than the render itself.
constexpr double kGridSpacing = 6.0;

struct Grid {
  int w = 0, h = 0;         // coarse size
  std::vector<int> x0, y0;  // full-resolution start of each coarse column / row (+ end)
};

Grid coarse_grid(int width, int height, double spacing) {
  const int f = std::max(1, static_cast<int>(spacing / kGridSpacing));
  Grid g;
  g.w = std::max(1, width / f);
  g.h = std::max(1, height / f);
  for (int i = 0; i <= g.w; ++i) g.x0.push_back(static_cast<int>(std::int64_t(i) * width / g.w));
  for (int j = 0; j <= g.h; ++j) g.y0.push_back(static_cast<int>(std::int64_t(j) * height / g.h));
  return g;
}

// Box average of the darkness over each coarse cell.
DensityMap coarse_target(const DensityMap& dark, const Grid& g) {
  std::vector<double> v(static_cast<std::size_t>(g.w) * g.h, 0.0);
  for (int j = 0; j < g.h; ++j) {
    for (int i = 0; i < g.w; ++i) {
      double sum = 0.0;
      for (int y = g.y0[j]; y < g.y0[j + 1]; ++y)
        for (int x = g.x0[i]; x < g.x0[i + 1]; ++x) sum += dark.at(x, y);
      const double n = double(g.x0[i + 1] - g.x0[i]) * double(g.y0[j + 1] - g.y0[j]);
      v[static_cast<std::size_t>(j) * g.w + i] = sum / n;
    }
  }
  return DensityMap(g.w, g.h, std::move(v));
}

// Bilinear interpolation of a coarse field back to every full-resolution pixel.
std::vector<double> upsample(const std::vector<double>& field, const Grid& g, int width,
                             int height) {
  std::vector<double> out(static_cast<std::size_t>(width) * height);
  auto coord = [](double u, int n, int& i0, double& t) {
    u = std::clamp(u, 0.0, double(n - 1));
    i0 = std::min(static_cast<int>(u), std::max(0, n - 2));
    t = n > 1 ? u - i0 : 0.0;
  };
  for (int y = 0; y < height; ++y) {
    int j0;
    double ty;
    coord((y + 0.5) * g.h / height - 0.5, g.h, j0, ty);
    const int j1 = std::min(j0 + 1, g.h - 1);
    for (int x = 0; x < width; ++x) {
      int i0;
      double tx;
      coord((x + 0.5) * g.w / width - 0.5, g.w, i0, tx);
      const int i1 = std::min(i0 + 1, g.w - 1);
      auto at = [&](int i, int j) { return field[static_cast<std::size_t>(j) * g.w + i]; };
      out[static_cast<std::size_t>(y) * width + x] =
          (1 - ty) * ((1 - tx) * at(i0, j0) + tx * at(i1, j0)) +
          ty * ((1 - tx) * at(i0, j1) + tx * at(i1, j1));
    }
  }
  return out;
}

// A render measured against the photo on the coarse grid.
struct ToneCheck {
  Grid grid;
  DensityMap target;     // the photo's darkness, box-averaged onto the grid
  Coverage coverage;     // the drawing rasterised on the grid
  double spacing = 0.0;  // h in grid cells
  ToneReport tone;       // at sigma = h and 2h
  // MAE at 2h, the figure the passes minimise (at h the lines' own texture dominates it).
  double mae() const { return tone.per_sigma[1].mae; }
};

ToneCheck check_tone(const RenderResult& r, const DensityMap& dark) {
  ToneCheck c;
  c.grid = coarse_grid(dark.width(), dark.height(), spacing(dark, r.count));
  c.target = coarse_target(dark, c.grid);
  c.spacing = spacing(c.target, r.count);
  c.coverage = rasterize_on_grid(r.drawing, c.grid.w, c.grid.h);
  EvalOptions eo;
  eo.sigmas = {c.spacing, kLocalSigma * c.spacing};
  eo.bins = kCurveBins;
  c.tone = evaluate_coverage(c.coverage, c.target, eo);
  return c;
}

// Folds one measurement into the corrections: the tone curve, then the local residual.
void update_calibration(Calibration& cal, const ToneCheck& c, const DensityMap& dark,
                        double ink_exponent) {
  cal.lut = update_lut(cal.lut, c.tone.per_sigma[0].curve);
  const Grid& g = c.grid;
  const double sigma = kLocalSigma * c.spacing;
  const std::vector<double> cov(c.coverage.ink.begin(), c.coverage.ink.end());
  const std::vector<double> bc = gaussian_blur(cov, g.w, g.h, sigma);
  const std::vector<double> bt = gaussian_blur(c.target.values(), g.w, g.h, sigma);
  std::vector<double> log_q(bc.size()), bin_sum(kCurveBins, 0.0), bin_n(kCurveBins, 0.0);
  std::vector<int> bin(bc.size());
  for (std::size_t i = 0; i < bc.size(); ++i) {
    log_q[i] = std::log((bt[i] + kFloor) / (bc[i] + kFloor));
    bin[i] = std::clamp(static_cast<int>(bt[i] * kCurveBins), 0, kCurveBins - 1);
    bin_sum[bin[i]] += log_q[i];
    bin_n[bin[i]] += 1.0;
  }
  const double p = kDamping / ink_exponent;
  std::vector<double> step(bc.size());
  for (std::size_t i = 0; i < bc.size(); ++i) {
    const double residual = log_q[i] - bin_sum[bin[i]] / bin_n[bin[i]];
    step[i] = std::clamp(std::exp(p * residual), 1.0 / kMaxStep, kMaxStep);
  }
  const std::vector<double> full = upsample(step, g, dark.width(), dark.height());
  if (cal.local.empty()) cal.local.assign(full.size(), 1.0);
  for (std::size_t i = 0; i < full.size(); ++i) cal.local[i] *= full[i];
}

DensityMap calibrated_density(const DensityMap& dark, const Calibration& cal, bool pre,
                              const PreprocessOptions& preprocessing) {
  const DensityMap source = corrected(dark, cal.lut);
  DensityMap density = pre ? preprocess(source, preprocessing) : source;
  if (cal.local.empty()) return density;
  std::vector<double> v = density.values();
  for (std::size_t i = 0; i < v.size(); ++i) v[i] *= cal.local[i];
  return DensityMap(density.width(), density.height(), std::move(v));
}

// One render() call: its input, the photo's darkness and the progress of all its renders.
struct Job {
  const Image& image;
  const DensityMap& dark;
  detail::JobProgress progress;
  // The tour asked for, when the renders that are only measured use quick ones (else null);
  // `toured` once the render kept already has it.
  const TourOptions* final_tour = nullptr;
  bool toured = false;
};

// Relative cost of one render's stages, for the job's progress: stippling 1 per point; a
// tour's construction and first local search ~0.15 per point (~0.085 with the quick search:
// 1.75 s against 3.12 s at 250,000 points), each kick ~0.33 (measured at 160,000 points; a
// tour ended by its time limit only is counted as 2 kicks per point); the other styles' nets
// ~0.05 per point and a density division ~0.3 (estimates: they are small next to the
// stippling).
constexpr double kQuickTourCost = 0.15;
constexpr double kQuickSearchTourCost = 0.085;
constexpr double kKickCost = 0.33;
constexpr double kTimedKicksPerPoint = 2.0;

// A negative `count` (a correction of the plan) counts no kicks from the points.
double tour_cost(const TourOptions& tour, double count) {
  const std::int64_t kicks = kick_count(tour, static_cast<std::size_t>(std::max(0.0, count)));
  const double counted = kicks < 0 ? kTimedKicksPerPoint * count : static_cast<double>(kicks);
  return count * (tour.quick_search ? kQuickSearchTourCost : kQuickTourCost) + kKickCost * counted;
}

// Of connecting `count` points.
double connect_cost(const RenderOptions& o, double count) {
  const Style style = o.connect.style;
  if (style_info(style).family == StyleFamily::kDensityDivision) return 0.0;
  if (style == Style::kStipples) return 0.0;
  if (style != Style::kTsp) return 0.05 * count;
  return tour_cost(o.connect.tour, count);
}

// Of the tour that follows the renders, if any.
double final_tour_cost(const Job& job, double count) {
  return job.final_tour != nullptr ? tour_cost(*job.final_tour, count) : 0.0;
}

// A CCCVT costs about max_iterations + 10 power diagrams (stipple.hpp).
double stipple_cost(const StippleOptions& o) {
  return (o.max_iterations + 10.0) / (StippleOptions{}.max_iterations + 10.0);
}

double render_cost(const RenderOptions& o, double count) {
  const bool divided = style_info(o.connect.style).family == StyleFamily::kDensityDivision;
  return count * (divided ? 0.3 : stipple_cost(o.stipple)) + connect_cost(o, count);
}

// `options` resolved by render(): the style's pre-processing and balance, the ink target and the
// pen in pixels (ink.fixed_width) are set, and so is every stage's progress callback.
RenderResult render_once(Job& job, const DensityMap& density, const RenderOptions& options,
                         int count) {
  const double cost = render_cost(options, count);
  job.progress.begin(cost, count, 1.0 - connect_cost(options, count) / cost);
  const Image& image = job.image;
  const DensityMap& dark = job.dark;
  RenderResult result;
  result.image_ink = dark.total();
  result.count = count;
  result.preprocessed = *options.preprocess;
  const Style style = options.connect.style;
  if (style_info(style).family == StyleFamily::kDensityDivision) {
    result.drawing = rd_drawing(divide(density, count), style);
  } else {
    StippleOptions so = options.stipple;
    so.count = count;
    result.stipples = stipple(density, so);
    result.drawing = connect(result.stipples.points, image.width, image.height, options.connect);
  }
  result.ink = apply_equal_ink(result.drawing, options.ink);
  return result;
}

// The pen-width solve stops here: beyond, one render takes many minutes.
constexpr double kMaxPenPoints = 5e6;

// The point count at which a pen of the render's width lays down the image's ink, from that
// render's measured ink ratio and the law coverage ~ n^alpha. Throws when the pen is too thin.
double count_for_pen(const RenderResult& r, double alpha, double pen_px) {
  if (!(r.ink.measured_ratio > 0.0) && r.ink.nominal_width > 0.0) {
    throw OptionError("pen_width_mm", "too thin for this drawing: it lays down no measurable ink");
  }
  const double n_want = r.count * std::pow(1.0 / r.ink.measured_ratio, 1.0 / alpha);
  if (n_want > 2.0 * kMaxPenPoints) {
    char why[200];
    std::snprintf(why, sizeof why,
                  "too thin for this drawing: a %.3g px pen needs about %.2g points, more "
                  "than the limit of %.0f (use a wider pen or a smaller page)",
                  pen_px, n_want, kMaxPenPoints);
    throw OptionError("pen_width_mm", why);
  }
  return n_want;
}

// One render at the options' count, or, with a pen width, the count solved for equal ink to
// `tolerance` (ink ratio 1 +- tolerance; at most pen_iterations renders).
constexpr double kInkTolerance = 0.02;
RenderResult render_for_ink(Job& job, const DensityMap& density, const RenderOptions& options,
                            double tolerance = kInkTolerance) {
  RenderResult r = render_once(job, density, options, options.stipple.count);
  if (!(options.plot.pen_width_mm > 0.0)) return r;
  // Pen given: solve n with coverage(n) = ink. Start from the style's power law coverage ~
  // n^alpha (StyleInfo::ink_exponent), then secant steps on log n.
  double alpha = style_info(options.connect.style).ink_exponent;
  double n_want = count_for_pen(r, alpha, options.ink.fixed_width);
  RenderResult best = r;
  double n_prev = r.count, ratio_prev = r.ink.measured_ratio;
  for (int it = 1; it < options.calibration.pen_iterations; ++it) {
    if (std::abs(ratio_prev - 1.0) < tolerance || !(ratio_prev > 0)) break;
    if (it > 1) n_want = n_prev * std::pow(1.0 / ratio_prev, 1.0 / alpha);
    const double n_next = std::clamp(n_want, 1.0, kMaxPenPoints);
    const int n = static_cast<int>(std::lround(n_next));
    if (n == static_cast<int>(n_prev)) break;
    job.progress.expect(render_cost(options, n));  // a step the job's plan did not count
    RenderResult next = render_once(job, density, options, n);
    const double ratio = next.ink.measured_ratio;
    if (ratio > 0 && ratio != ratio_prev) {
      const double a = std::log(ratio / ratio_prev) / std::log(n / n_prev);
      if (std::isfinite(a)) alpha = std::clamp(a, 0.2, 1.5);
    }
    if (std::abs(ratio - 1.0) < std::abs(best.ink.measured_ratio - 1.0)) best = next;
    n_prev = n, ratio_prev = ratio;
  }
  return best;
}

// Every stage that reports progress reports it to `progress`.
void set_stage_progress(RenderOptions& o, const ProgressCallback& progress) {
  o.stipple.progress = progress;
  o.connect.progress = progress;
  o.connect.tour.progress = progress;
}

// What depends on more than one stage, resolved once: see RenderOptions.
RenderOptions resolved(const RenderOptions& options, const Image& image) {
  RenderOptions o = options;
  const Style style = o.connect.style;
  o.preprocess = o.preprocess.value_or(style_info(style).preprocess);
  if (!style_info(style).voronoi_balance) o.stipple.balance_passes = 0;
  if (o.plot.pen_width_mm > 0.0) {
    const bool dots = style_info(style).family == StyleFamily::kDots;
    const double mm = dots && o.plot.dot_size_mm > 0.0 ? o.plot.dot_size_mm : o.plot.pen_width_mm;
    o.ink.fixed_width = mm / plot_mm_per_unit(image.width, image.height, o.plot);
    if (o.ink.fixed_width > std::max(image.width, image.height) / 4.0) {
      throw OptionError("pen_width_mm", "is wider than a quarter of the drawing");
    }
  }
  return o;
}

// Render k of N reports its stages as "stipple k/N" (plain names for a single render), with
// `scale` ("coarse") for the reduced problem.
void label_progress(RenderOptions& o, Job& job, std::string_view scale, int k, int renders) {
  char tail[64] = "";
  if (renders > 1) {
    std::snprintf(tail, sizeof tail, "%s%.*s %d/%d", scale.empty() ? "" : " ",
                  static_cast<int>(scale.size()), scale.data(), k, renders);
  } else if (!scale.empty()) {
    std::snprintf(tail, sizeof tail, " %.*s", static_cast<int>(scale.size()), scale.data());
  }
  set_stage_progress(o, job.progress.stages(tail));
}

// Renders with `passes` calibration passes, starting from `cal`, and returns the render closest
// to the photo; `cal` is left at the corrections that made it. (A pass that made the render
// worse does not end the passes: on camera at 3000 points, rd-tree's second pass then recovers
// from its first, gamma 1.040 instead of 0.875.)
RenderResult calibrated_renders(Job& job, RenderOptions opts, int passes, std::string_view scale,
                                Calibration& cal, double ink_tolerance = kInkTolerance) {
  const DensityMap& dark = job.dark;
  const bool pre = *opts.preprocess;
  const int renders = passes + 1;
  label_progress(opts, job, scale, 1, renders);
  RenderResult r = render_for_ink(job, calibrated_density(dark, cal, pre, opts.preprocessing), opts,
                                  ink_tolerance);
  if (renders == 1) return r;
  // Keep the best render seen: a pass can overshoot where stipples rearrange.
  const double ink_exponent = style_info(opts.connect.style).ink_exponent;
  ToneCheck check = check_tone(r, dark);
  RenderResult best = r;
  Calibration best_cal = cal;
  double best_mae = check.mae();
  for (int k = 2; k <= renders; ++k) {
    opts.stipple.count = r.count;  // with a pen, the last solved count is the next first guess
    update_calibration(cal, check, dark, ink_exponent);
    label_progress(opts, job, scale, k, renders);
    r = render_for_ink(job, calibrated_density(dark, cal, pre, opts.preprocessing), opts,
                       ink_tolerance);
    check = check_tone(r, dark);  // the last render is only measured, not folded in
    if (check.mae() < best_mae) best = r, best_cal = cal, best_mae = check.mae();
  }
  cal = std::move(best_cal);
  return best;
}

// Coarse to fine: with many points, the pen solve and the calibration passes run on a reduced
// problem of about kCoarsePoints points, and the full-size render follows once, with the count
// scaled up and the corrections found there (refined on a preview first, full_size_render).
// The reduction keeps what the ink and the tone depend on: the pen in point spacings (n / k
// points and a pen sqrt(k) wider give lines and dots the same ink: coverage ~ w sqrt(n) resp.
// n w^2), and the darkness itself.
constexpr double kCoarsePoints = 10000.0;
constexpr double kMinReduction = 3.0;  // below this, the reduced problem saves too little
// With a pen every pass solves the count, 2-3 renders each, so the reduced problem pays sooner
// (A3 landscape, 0.5 mm pen, voronoi: ~30,000 points).
constexpr double kMinPenReduction = 1.5;
constexpr int kFullPasses = 1;
// The coarse count is solved closer than the full size's 2 %: its error carries over, and a
// coarse render costs ~1/25 of a full one (A4, 0.3 mm pen: coarse 0.985 became 0.978 at full
// size, outside 2 %, and cost a second full-size stippling).
constexpr double kCoarseInkTolerance = 0.005;

// The full-size pass measures a preview: a shorter CCCVT (8 Lloyd iterations instead of 20, no
// Voronoi balancing, capacities to 1 %) with the count the coarse level solved, a tour from the
// quick first search (~0.14 % longer, in half the time: docs/pipeline.md), its line width
// set for equal ink (its less settled points make a ~4 % longer tour, so the pen's width would
// carry ~4 % more ink and bias the measured curve). On the A4 job (camera, 0.3 mm pen, 165,434
// points) it costs ~45 % of a full stippling and measured gamma 1.007 / MAE(2h) 0.0111, against
// 1.006 / 0.0113 with a full render (6 iterations: gamma 1.009).
constexpr int kPreviewIterations = 8;
constexpr double kPreviewCapacityTolerance = 1e-2;

RenderOptions preview_of(const RenderOptions& o) {
  RenderOptions p = o;
  p.stipple.max_iterations = std::min(o.stipple.max_iterations, kPreviewIterations);
  p.stipple.balance_passes = 0;
  p.stipple.capacity_tolerance = std::max(o.stipple.capacity_tolerance, kPreviewCapacityTolerance);
  p.ink.fixed_width = 0.0;
  p.connect.tour.quick_search = true;
  return p;
}

double full_size_cost(const RenderOptions& o, double count, int passes) {
  return render_cost(o, count) + passes * render_cost(preview_of(o), count);
}

// The full-size renders of coarse to fine: with a pass, a preview measured against the photo
// refines the local correction at the real point spacing, and the render that follows is kept.
// That one is final, so it gets the tour asked for at once (not a quick one, then the tour).
RenderResult full_size_render(Job& job, RenderOptions full, int passes, Calibration& cal) {
  const DensityMap& dark = job.dark;
  const bool pre = *full.preprocess;
  if (passes > 0) {
    RenderOptions preview = preview_of(full);
    label_progress(preview, job, "preview", 1, 1);
    const RenderResult first = render_once(
        job, calibrated_density(dark, cal, pre, full.preprocessing), preview, full.stipple.count);
    update_calibration(cal, check_tone(first, dark), dark,
                       style_info(full.connect.style).ink_exponent);
  }
  if (job.final_tour != nullptr) {
    // The plan counted a quick tour here and the final tour after it.
    job.progress.expect(-connect_cost(full, full.stipple.count));
    full.connect.tour = *job.final_tour;
    job.toured = true;
  }
  label_progress(full, job, job.toured ? "final" : "", 1, 1);
  return render_for_ink(job, calibrated_density(dark, cal, pre, full.preprocessing), full);
}

// Whether a quick tour differs from the one asked for.
bool quick_tours(const RenderOptions& o) {
  return o.connect.style == Style::kTsp && o.connect.tour.max_kicks != 0;
}

RenderResult toured(Job& job, RenderResult r, RenderOptions options) {
  job.progress.begin(connect_cost(options, r.count), r.count, 0.0);
  set_stage_progress(options, job.progress.stages(" final"));
  r.drawing = connect(r.stipples.points, job.image.width, job.image.height, options.connect);
  r.ink = apply_equal_ink(r.drawing, options.ink);
  return r;
}

constexpr double kPenRestGuess = 50.0;  // A4 with a 0.3 mm pen: ~70 times the estimate

RenderResult best_render(Job& job, RenderOptions opts) {
  const DensityMap& dark = job.dark;
  const int passes = opts.calibration.passes;
  const bool pen = opts.plot.pen_width_mm > 0.0;
  Calibration cal;
  double n = opts.stipple.count;
  if (pen) {
    // The count the pen needs, from one render at the first guess.
    RenderOptions first = opts;
    label_progress(first, job, "estimate", 1, 1);
    // Until the count is known, the rest of the job is planned as kPenRestGuess estimates.
    const double estimate = render_cost(opts, n);
    job.progress.expect((1.0 + kPenRestGuess) * estimate);
    const RenderResult r =
        render_once(job, calibrated_density(dark, cal, *opts.preprocess, opts.preprocessing), first,
                    opts.stipple.count);
    n = std::clamp(
        count_for_pen(r, style_info(opts.connect.style).ink_exponent, opts.ink.fixed_width), 1.0,
        kMaxPenPoints);
    opts.stipple.count = static_cast<int>(std::lround(n));
    job.progress.expect(-kPenRestGuess * estimate);
  }
  job.progress.expect(final_tour_cost(job, n));
  const double reduction = n / kCoarsePoints;
  if (reduction < (pen ? kMinPenReduction : kMinReduction) || (passes == 0 && !pen)) {
    job.progress.expect((passes + 1) * render_cost(opts, n));
    return calibrated_renders(job, opts, passes, "", cal);
  }
  RenderOptions coarse = opts;
  coarse.stipple.count = static_cast<int>(std::lround(n / reduction));
  if (pen) coarse.ink.fixed_width *= std::sqrt(reduction);
  const int full_passes = std::min(passes, kFullPasses);
  job.progress.expect((passes + 1) * render_cost(opts, coarse.stipple.count) +
                      full_size_cost(opts, n, full_passes));
  const RenderResult small =
      calibrated_renders(job, coarse, passes, "coarse", cal, kCoarseInkTolerance);
  RenderOptions full = opts;
  if (pen) {
    // The coarse count corrected for the ink error it was accepted with, by one more step.
    const double exponent = style_info(opts.connect.style).ink_exponent;
    const double solved = count_for_pen(small, exponent, coarse.ink.fixed_width);
    full.stipple.count =
        static_cast<int>(std::lround(std::clamp(solved * reduction, 1.0, kMaxPenPoints)));
    const double more = full.stipple.count - n;  // the plan counted n points
    job.progress.expect(full_size_cost(opts, more, full_passes) +
                        final_tour_cost(job, full.stipple.count) - final_tour_cost(job, n));
  }
  return full_size_render(job, full, full_passes, cal);
}

// Renders that are only measured (the pen estimate, the pen solve's steps, the calibration
// passes) draw the tour with its construction and first local search only: on camera at
// 160,000 points the kicks shorten it by 0.4 % and move MAE(2h) by 1e-4, yet take ~4/5 of
// the tour's time. The render kept is then toured with the options asked for (the full-size
// render of coarse to fine is toured so at once).
RenderResult measured_render(Job& job, const RenderOptions& opts) {
  const bool measured = opts.calibration.passes > 0 || opts.plot.pen_width_mm > 0.0;
  if (!measured || !quick_tours(opts)) return best_render(job, opts);
  RenderOptions quick = opts;
  quick.connect.tour.max_kicks = 0;
  job.final_tour = &opts.connect.tour;
  RenderResult r = best_render(job, quick);
  return job.toured ? r : toured(job, std::move(r), opts);
}

}  // namespace

RenderResult render(const Image& image, const RenderOptions& options) {
  options.validate();
  const DensityMap dark = darkness(image, options.tone_space);
  if (!(dark.total() > 0.0)) throw Error("image", "has no ink (it is all white)");
  RenderOptions opts = resolved(options, image);
  opts.ink.target_ink = dark.total();
  Job job{image, dark, detail::JobProgress(opts.progress)};
  RenderResult r = measured_render(job, opts);
  r.tone_space = options.tone_space;
  r.plot = plot(r.drawing, opts.plot);
  r.plot.tone_space = options.tone_space;
  return r;
}

double estimate_memory(int width, int height, double points) {
  return 150.0 * width * static_cast<double>(height) + 3072.0 * points + 64e6;
}

}  // namespace scribble
