// Tone evaluation on synthetic inputs with known answers.
#include "scribble/evaluate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scribble/chart.hpp"
#include "scribble/error.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

// The chart as drawn: its pixel values are 1 - d for the darkness d it stands for.
DensityMap chart_target(ChartKind kind, int w, int h) {
  return darkness(make_chart(kind, w, h), ToneSpace::kPixel);
}

Coverage coverage_from(const DensityMap& d, double (*f)(double)) {
  Coverage c;
  c.width = d.width();
  c.height = d.height();
  for (double v : d.values()) c.ink.push_back(static_cast<float>(f(v)));
  return c;
}

EvalOptions sigmas(std::vector<double> s) {
  EvalOptions o;
  o.sigmas = std::move(s);
  return o;
}

TEST(EvaluateCoverage, ExactCoverageHasNoErrorAndGammaOne) {
  const DensityMap target = chart_target(ChartKind::kPatches, 96, 96);
  const ToneReport r =
      evaluate_coverage(coverage_from(target, [](double d) { return d; }), target, sigmas({0, 2}));
  EXPECT_NEAR(r.ink_ratio, 1.0, 1e-6);
  ASSERT_EQ(r.per_sigma.size(), 2u);
  for (const SigmaReport& s : r.per_sigma) {
    EXPECT_LT(s.mae, 1e-6);
    EXPECT_GT(s.psnr, 100.0);
    EXPECT_NEAR(s.ssim, 1.0, 1e-9);
    EXPECT_NEAR(s.gamma, 1.0, 1e-4);
    EXPECT_GE(s.fit_bins, 10);
  }
}

TEST(EvaluateCoverage, SqrtRenderingHasGammaHalf) {
  const DensityMap target = chart_target(ChartKind::kRamp, 128, 64);
  const Coverage c = coverage_from(target, [](double d) { return std::sqrt(d); });
  const ToneReport r = evaluate_coverage(c, target, sigmas({0, 1.5, 4}));
  for (const SigmaReport& s : r.per_sigma) {
    EXPECT_NEAR(s.gamma, 0.5, 0.02) << "sigma " << s.sigma;
    EXPECT_GT(s.fit_r2, 0.99);
    EXPECT_GT(s.mae, 0.1);
  }
  EXPECT_GT(r.ink_ratio, 1.2);
}

TEST(EvaluateCoverage, SqrtRenderingOfPatchesHasGammaHalf) {
  const int w = 128, h = 96;
  const DensityMap target = chart_target(ChartKind::kPatches, w, h);
  const Coverage c = coverage_from(target, [](double d) { return std::sqrt(d); });
  // Unblurred, every pixel sits exactly on the law.
  EXPECT_NEAR(evaluate_coverage(c, target, sigmas({0})).per_sigma[0].gamma, 0.5, 1e-3);
  // Patch by patch, away from the edges.
  std::vector<double> ds, rs;
  for (const PatchTone& p : measure_patches(c, chart_patches(w, h), 2)) {
    EXPECT_GT(p.pixels, 100u);
    ds.push_back(p.target);
    rs.push_back(p.rendered);
  }
  const ToneFit fit = fit_tone_law(ds, rs, 0.05);
  EXPECT_EQ(fit.points, 16);
  EXPECT_NEAR(fit.gamma, 0.5, 1e-3);
  EXPECT_NEAR(fit.offset, 0.0, 1e-3);
  EXPECT_TRUE(std::isnan(fit_tone_law({0.5, 0.5}, {0.2, 0.3}, 0.05).gamma));
}

TEST(FitToneLaw, RecoversPowerLawsAndScales) {
  for (double g : {0.5, 1.0, 1.7}) {
    std::vector<double> ds, rs;
    for (int k = 1; k <= 12; ++k) {
      ds.push_back(k / 13.0);
      rs.push_back(0.8 * std::pow(k / 13.0, g));
    }
    const ToneFit fit = fit_tone_law(ds, rs, 0.05);
    EXPECT_NEAR(fit.gamma, g, 1e-4);
    EXPECT_NEAR(fit.offset, std::log(0.8), 1e-4);
    EXPECT_NEAR(fit.r2, 1.0, 1e-9);
  }
  // Nothing rendered: no scale, so no fit; zero-rendered bins are data, not skipped.
  EXPECT_TRUE(std::isnan(fit_tone_law({0.2, 0.6}, {0.0, 0.0}, 0.05).gamma));
  EXPECT_EQ(fit_tone_law({0.2, 0.6}, {0.0, 0.5}, 0.05).points, 2);
}

TEST(FitToneLaw, AFaintBinWithStrayInkDoesNotDecideGamma) {
  // Right everywhere except the lightest bin, drawn at 2.5x its darkness (a few stray lines):
  // the error there is 0.09 of darkness. A log-log fit would make that its biggest residual.
  std::vector<double> ds, rs, ws;
  for (int k = 1; k <= 15; ++k) {
    ds.push_back(k / 16.0);
    rs.push_back(k == 1 ? 2.5 / 16.0 : k / 16.0);
    ws.push_back(1.0);
  }
  EXPECT_NEAR(fit_tone_law(ds, rs, 0.05).gamma, 1.0, 0.05);
  // A real bend (the darks saturating) is still seen.
  std::vector<double> bent = ds;
  for (double& r : bent) r = std::min(r, 0.6);
  EXPECT_LT(fit_tone_law(ds, bent, 0.05).gamma, 0.8);
  // Weights: a bin that holds most pixels pulls the fit towards it.
  std::vector<double> two_laws = ds;
  for (std::size_t i = 0; i < ds.size(); ++i) two_laws[i] = i < 7 ? ds[i] * ds[i] : ds[i];
  ws.assign(ds.size(), 1.0);
  const double even = fit_tone_law(ds, two_laws, 0.05, ws).gamma;
  for (std::size_t i = 0; i < 7; ++i) ws[i] = 100.0;
  EXPECT_GT(fit_tone_law(ds, two_laws, 0.05, ws).gamma, even + 0.2);
}

TEST(EvaluateCoverage, PatchesOptionMeasuresTheChart) {
  const int w = 120, h = 96;
  const DensityMap target = chart_target(ChartKind::kPatches, w, h);
  EvalOptions o = sigmas({2});
  o.patches = true;
  const ToneReport r = evaluate_coverage(
      coverage_from(target, [](double d) { return d * std::sqrt(d); }), target, o);
  ASSERT_EQ(r.patches.size(), 16u);
  EXPECT_EQ(r.patch_fit.points, 16);
  EXPECT_NEAR(r.patch_fit.gamma, 1.5, 1e-3);
  EXPECT_NEAR(r.patches[3].rendered, std::pow(r.patches[3].target, 1.5), 1e-3);
  const DensityMap ramp = chart_target(ChartKind::kRamp, w, h);
  EXPECT_THROW(evaluate_coverage(coverage_from(ramp, [](double d) { return d; }), ramp, o), Error);
}

TEST(EvaluateCoverage, SquaredRenderingHasGammaTwo) {
  const DensityMap target = chart_target(ChartKind::kRamp, 128, 32);
  const ToneReport r = evaluate_coverage(coverage_from(target, [](double d) { return d * d; }),
                                         target, sigmas({1.0}));
  EXPECT_NEAR(r.per_sigma[0].gamma, 2.0, 0.05);
  EXPECT_NEAR(r.ink_ratio, 2.0 / 3.0, 0.01);  // integral of d^2 over the integral of d
}

TEST(EvaluateCoverage, ToneCurveCoversEveryPixelInOrder) {
  const DensityMap target = chart_target(ChartKind::kRamp, 64, 16);
  EvalOptions o = sigmas({2.0});
  o.bins = 8;
  const ToneReport r =
      evaluate_coverage(coverage_from(target, [](double d) { return d; }), target, o);
  const std::vector<ToneBin>& curve = r.per_sigma[0].curve;
  ASSERT_EQ(curve.size(), 8u);
  std::size_t total = 0;
  for (std::size_t k = 0; k < curve.size(); ++k) {
    total += curve[k].count;
    EXPECT_NEAR(curve[k].lo, static_cast<double>(k) / 8.0, 1e-12);
    EXPECT_NEAR(curve[k].hi, static_cast<double>(k + 1) / 8.0, 1e-12);
    EXPECT_GT(curve[k].count, 0u);
    EXPECT_GE(curve[k].target_mean, curve[k].lo - 1e-12);
    EXPECT_LE(curve[k].target_mean, curve[k].hi + 1e-12);
  }
  EXPECT_EQ(total, 64u * 16u);
}

TEST(EvaluateCoverage, DefaultSigmasFollowThePointSpacing) {
  const DensityMap target = test::density_of(test::flat_image(100, 64, 0.4));
  Coverage c = coverage_from(target, [](double d) { return d; });
  EvalOptions o;
  EXPECT_THROW(evaluate_coverage(c, target, o), Error);  // neither sigmas nor n
  o.point_count = 16;
  const ToneReport r = evaluate_coverage(c, target, o);
  EXPECT_NEAR(r.spacing, 20.0, 1e-12);
  EXPECT_EQ(r.point_count, 16);
  ASSERT_EQ(r.per_sigma.size(), 2u);
  EXPECT_NEAR(r.per_sigma[0].sigma, 20.0, 1e-12);
  EXPECT_NEAR(r.per_sigma[1].sigma, 40.0, 1e-12);
  EXPECT_TRUE(std::isnan(r.per_sigma[0].gamma));  // a flat target has no slope to fit
  EXPECT_LE(r.per_sigma[0].fit_bins, 1);
}

TEST(EvaluateCoverage, RejectsMismatchAndBadOptions) {
  const DensityMap target = test::density_of(test::flat_image(10, 10, 0.5));
  Coverage c;
  c.width = 10;
  c.height = 9;
  c.ink.assign(90, 0.5f);
  EXPECT_THROW(evaluate_coverage(c, target, sigmas({1})), Error);
  c.height = 10;
  c.ink.assign(100, 0.5f);
  EXPECT_THROW(evaluate_coverage(c, target, sigmas({-1})), Error);
  EXPECT_THROW(evaluate_coverage(c, target, sigmas({NAN})), Error);
  EvalOptions o = sigmas({1});
  o.bins = 0;
  EXPECT_THROW(evaluate_coverage(c, target, o), Error);
  o = sigmas({1});
  o.supersample = 0;
  EXPECT_THROW(evaluate_coverage(c, target, o), Error);
  o = sigmas({1});
  o.progress = [](const Progress&) { return false; };
  EXPECT_THROW(evaluate_coverage(c, target, o), Cancelled);
}

// Horizontal lines of width w every p pixels, running past both sides of the frame.
Drawing stripes(int width, int height, double w, double p) {
  Drawing d;
  d.width = width;
  d.height = height;
  d.line_width = w;
  for (double y = p / 2; y < height; y += p)
    d.lines.push_back({{{-5.0, y}, {width + 5.0, y}}, false});
  return d;
}

TEST(Evaluate, LinesOfKnownCoveragePaintAFlatTarget) {
  const DensityMap target = test::density_of(test::flat_image(64, 48, 0.25));
  const ToneReport r = evaluate(stripes(64, 48, 1.0, 4.0), target, sigmas({4.0, 8.0}));
  EXPECT_NEAR(r.ink_ratio, 1.0, 0.01);
  for (const SigmaReport& s : r.per_sigma) {
    EXPECT_LT(s.mae, 0.005) << s.sigma;
    EXPECT_GT(s.ssim, 0.99);
  }
}

TEST(Evaluate, DotsOfKnownAreaPaintAFlatTarget) {
  const int w = 60, h = 60;
  const double p = 6.0, d = 0.3;
  Drawing dots;
  dots.width = w;
  dots.height = h;
  dots.dot_diameter = 2.0 * std::sqrt(d * p * p / std::numbers::pi);
  for (double y = p / 2; y < h; y += p) {
    for (double x = p / 2; x < w; x += p) dots.dots.push_back({x, y});
  }
  const DensityMap target = test::density_of(test::flat_image(w, h, d));
  const ToneReport r = evaluate(dots, target, sigmas({6.0}));
  EXPECT_NEAR(r.ink_ratio, 1.0, 0.01);
  EXPECT_LT(r.per_sigma[0].mae, 0.01);
  EXPECT_EQ(estimate_point_count(dots), 100);
}

// Stripes whose spacing varies across the image: a drawing with many tones.
Drawing varying_stripes(int w, int h) {
  Drawing d;
  d.width = w;
  d.height = h;
  d.line_width = 1.2;
  for (double x = 2.0; x < w; x += 2.0 + x / 8.0)
    d.lines.push_back({{{x, -3.0}, {x, h + 3.0}}, false});
  return d;
}

TEST(Evaluate, ADrawingThatPaintsItsOwnCoverageHasNoErrorAndGammaOne) {
  const Drawing drawing = varying_stripes(120, 40);
  const Coverage c = rasterize_on_grid(drawing, 120, 40);
  const DensityMap target(120, 40, std::vector<double>(c.ink.begin(), c.ink.end()));
  const ToneReport r = evaluate(drawing, target, sigmas({0, 3}));
  EXPECT_NEAR(r.ink_ratio, 1.0, 1e-9);
  for (const SigmaReport& s : r.per_sigma) {
    EXPECT_LT(s.mae, 1e-9);
    EXPECT_NEAR(s.ssim, 1.0, 1e-9);
    EXPECT_NEAR(s.gamma, 1.0, 1e-6);
    EXPECT_GE(s.fit_bins, 3);
  }
}

TEST(Evaluate, TheFrameIsScaledOntoTheTargetGrid) {
  // The same stripes drawn in a frame twice as large, with a pen twice as wide.
  const DensityMap target = test::density_of(test::flat_image(64, 48, 0.25));
  Drawing big = stripes(128, 96, 2.0, 8.0);
  const ToneReport r = evaluate(big, target, sigmas({4.0}));
  EXPECT_NEAR(r.ink_ratio, 1.0, 0.01);
  EXPECT_LT(r.per_sigma[0].mae, 0.005);
  big.height = 120;  // aspect ratio no longer matches
  EXPECT_THROW(evaluate(big, target, sigmas({4.0})), Error);
  big.width = 0;
  EXPECT_THROW(evaluate(big, target, sigmas({4.0})), Error);
}

TEST(Evaluate, DefaultPointCountIsTheDistinctVerticesAndDots) {
  Drawing d;
  d.width = 10;
  d.height = 10;
  d.lines.push_back({{{1, 1}, {2, 2}, {3, 1}}, true});
  d.lines.push_back({{{2, 2}, {5, 5}}, false});
  d.dots = {{7, 7}};
  d.dot_diameter = 1.0;
  EXPECT_EQ(estimate_point_count(d), 5);
  const DensityMap target = test::density_of(test::flat_image(10, 10, 0.1));
  const ToneReport r = evaluate(d, target, EvalOptions{});
  EXPECT_EQ(r.point_count, 5);
  EXPECT_NEAR(r.spacing, std::sqrt(100.0 / 5.0), 1e-12);
  Drawing empty;
  empty.width = empty.height = 10;
  EXPECT_THROW(evaluate(empty, target, EvalOptions{}), Error);
  EXPECT_NO_THROW(evaluate(empty, target, sigmas({1})));
}

// Ink conservation of the shared rasteriser: thin, non-overlapping lines at assorted angles
// cover w * L pixels^2, plus pi w^2 / 4 per line for the two round half-caps.
TEST(Rasterize, ThinLinesConserveInk) {
  Drawing d;
  d.width = 200;
  d.height = 200;
  for (double w : {0.3, 0.7, 1.5}) {
    d.line_width = w;
    d.lines.clear();
    for (int k = 0; k < 10; ++k) {
      const double a = 0.13 + 0.29 * k;  // angle, radians
      const Point c{20.0 + 18.0 * k, 100.0};
      const Point e{8.0 * std::cos(a), 80.0 * std::sin(a) + 1.0};
      d.lines.push_back({{{c.x - e.x, c.y - e.y}, {c.x + e.x, c.y + e.y}}, false});
    }
    const double wl = w * total_length(d);
    const double caps = 10 * std::numbers::pi * w * w / 4.0;
    const double total = rasterize(d).total();
    if (w < 1.0) {
      EXPECT_NEAR(total, wl, 0.01 * wl) << "w = " << w;
    }
    EXPECT_NEAR(total, wl + caps, 0.002 * wl) << "w = " << w;
    EXPECT_NEAR(rasterize_on_grid(d, 200, 200).total(), total, 1e-6 * wl) << "w = " << w;
  }
}

TEST(Rasterize, WideTargetsGetFewerSamplesNotAnError) {
  Drawing d;
  d.width = 9000;
  d.height = 4;
  d.line_width = 1.0;
  d.lines.push_back({{{100.0, 2.0}, {8900.0, 2.0}}, false});
  const Coverage c = rasterize_on_grid(d, 9000, 4, 8);
  EXPECT_EQ(c.width, 9000);
  EXPECT_NEAR(c.total(), 8800.0 + std::numbers::pi / 4.0, 0.01 * 8800.0);
}

TEST(Rasterize, OverlapsSaturateAndFarAwayGeometryIsClipped) {
  Drawing d = stripes(32, 32, 1.0, 4.0);
  Drawing twice = d;
  twice.lines.insert(twice.lines.end(), d.lines.begin(), d.lines.end());
  EXPECT_NEAR(rasterize_on_grid(twice, 32, 32).total(), rasterize_on_grid(d, 32, 32).total(), 1e-3);
  Drawing far = d;
  for (Polyline& l : far.lines) {
    l.points[0].x = -1e9;
    l.points[1].x = 1e9;
  }
  far.lines.push_back({{{-1e12, -1e12}, {-1e12 + 1, -1e12}}, false});
  const Coverage a = rasterize_on_grid(d, 32, 32), b = rasterize_on_grid(far, 32, 32);
  ASSERT_EQ(a.ink.size(), b.ink.size());
  for (std::size_t i = 0; i < a.ink.size(); ++i) EXPECT_NEAR(a.ink[i], b.ink[i], 1e-3);
}

}  // namespace
}  // namespace scribble
