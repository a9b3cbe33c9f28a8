// Stippling: capacity-constrained centroidal Voronoi tessellation on power diagrams
// (de Goes, Breeden, Ostromoukhov, Desbrun 2012, "Blue noise through optimal transport"),
// weighted Lloyd (Secord 2002), and density-proportional sampling.
// cccvt alternates (1) power weights solved by Newton so every cell holds total / n
// (transport.cpp) with (2) moves of the sites to their power-cell centroids, weights
// warm-started. Deviations from de Goes et al.: inside the Lloyd loop one inexact Newton step
// per iteration, taken together with the move (one power diagram per iteration), and only the
// last solve runs to capacity_tolerance; a tiny density floor (1e-6 of the mean) keeps every
// non-empty cell's mass positive on white paper; and a final Newton projection of the sites
// (`balance_passes` steps) makes the ordinary Voronoi cells of the output, not only its power
// cells, hold equal ink. See docs/stippling.md.
#include "scribble/stipple.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/parallel.hpp"
#include "scribble/error.hpp"
#include "stipple/cells.hpp"
#include "stipple/sample.hpp"
#include "stipple/transport.hpp"

namespace scribble {
namespace {

using detail::CellEvaluation;
using detail::CellIntegrator;

constexpr double kFloor = 1e-6;  // density floor, relative to the mean density
// Weight solves between Lloyd moves only steer the next move: to 5 % (from 0.5 %: camera,
// 287,000 points, 2 Newton steps instead of 3 in each of the early iterations' solves).
constexpr double kLloydTolerance = 5e-2;
constexpr int kLloydNewtonSteps = 3;
// A Lloyd iteration's combined step is kept while every cell holds > 1/4 of the target and
// none is off by half; else the weights are re-solved, from the step's weights (whose cells
// are at hand) unless a cell fell below kResolveFromStep of the target.
constexpr double kKeepMinMass = 0.25;
constexpr double kKeepMaxError = 0.5;
constexpr double kResolveFromStep = 0.1;
constexpr double kLloydCgTolerance = 0.05;  // inexact Newton steps inside the Lloyd loop
constexpr double kStartTolerance = 0.1;     // first weight solve, from the sampled points
constexpr double kStartCgTolerance = 0.01;
constexpr int kFinalNewtonSteps = 100;
constexpr double kBalanceTolerance = 1e-3;  // Voronoi balancing: max relative error
constexpr std::string_view kStage = "stipple";

struct Spread {
  double std_over_mean = 0.0;
  double max_over_mean = 0.0;
};

// Ink of each cell of the original density (the floor taken out again).
Spread spread_of(const CellEvaluation& eval, double floor, double mean) {
  Spread s;
  const double n = static_cast<double>(eval.cells.size());
  double sum2 = 0.0, mx = 0.0;
  for (const auto& c : eval.cells) {
    const double m = c.mass - floor * c.area;
    sum2 += (m - mean) * (m - mean);
    mx = std::max(mx, m);
  }
  s.std_over_mean = std::sqrt(sum2 / n) / mean;
  s.max_over_mean = mx / mean;
  return s;
}

// Moves every site to its cell centroid; returns the mean distance moved.
double lloyd_move(const CellEvaluation& eval, std::vector<Point>& sites) {
  double moved = 0.0;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const auto& c = eval.cells[i];
    if (!(c.mass > 0.0)) continue;
    const Point to{c.mx / c.mass, c.my / c.mass};
    moved += distance(sites[i], to);
    sites[i] = to;
  }
  return moved / static_cast<double>(sites.size());
}

Point clamp_to_frame(Point p, double width, double height) {
  return {std::clamp(p.x, 0.0, std::nextafter(width, 0.0)),
          std::clamp(p.y, 0.0, std::nextafter(height, 0.0))};
}

// Coincident sites would share one power cell; nudge repeats apart (never happens for sampled
// or centroidal sites, kept as a guard).
void separate_duplicates(std::vector<Point>& sites, double width, double height) {
  std::vector<std::size_t> order(sites.size());
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](std::size_t a, std::size_t b) {
    return sites[a].x < sites[b].x || (sites[a].x == sites[b].x && sites[a].y < sites[b].y);
  };
  std::sort(order.begin(), order.end(), less);
  for (std::size_t k = 1; k < order.size(); ++k) {
    Point& p = sites[order[k]];
    const Point& q = sites[order[k - 1]];
    if (std::abs(p.x - q.x) < 1e-9 && std::abs(p.y - q.y) < 1e-9) {
      const double step = 1e-6 * static_cast<double>(k % 1000 + 1);
      p = clamp_to_frame({p.x + step, p.y + (p.y + step < height ? step : -step)}, width, height);
    }
  }
}

double progress_of(int done, const StippleOptions& o) {
  const int passes = o.method == StippleMethod::kCccvt ? 2 : 1;
  return static_cast<double>(done) / static_cast<double>(o.max_iterations + passes);
}

void run_wcvt(const CellIntegrator& integ, const StippleOptions& o, std::vector<Point>& sites,
              CellEvaluation& eval, StippleResult& result) {
  const std::vector<double> zero(sites.size(), 0.0);
  detail::evaluate_cells(integ, sites, zero, false, eval);
  while (result.iterations < o.max_iterations) {
    const double moved = lloyd_move(eval, sites);
    ++result.iterations;
    detail::evaluate_cells(integ, sites, zero, false, eval);
    report_progress(o.progress, kStage, progress_of(result.iterations, o));
    if (moved < o.tolerance) break;
  }
}

void run_cccvt(const CellIntegrator& integ, const StippleOptions& o, std::vector<Point>& sites,
               CellEvaluation& eval, StippleResult& result) {
  const double n = static_cast<double>(sites.size());
  const double target = integ.total() / n;
  std::vector<double> weights(sites.size(), 0.0);
  int done = 0;  // work units reported: Lloyd iterations, then the balancing
  const auto poll = [&] { report_progress(o.progress, kStage, progress_of(done, o)); };
  auto solve = [&](double tolerance, double cg_tolerance, int steps, bool evaluated = false) {
    const auto s = detail::solve_weights(integ, sites, weights, target, tolerance, cg_tolerance,
                                         steps, eval, evaluated, poll);
    result.newton_steps += s.steps;
  };
  // Each Lloyd iteration costs one power diagram: the Newton step computed at the current
  // cells is applied together with the move to their centroids, and checked on the next
  // diagram; only if that went badly is the weight solve redone with damping.
  solve(kStartTolerance, kStartCgTolerance, kLloydNewtonSteps);
  std::vector<double> delta, trial(sites.size());
  while (result.iterations < o.max_iterations) {
    const bool stepped =
        detail::weight_newton_step(eval, target, kLloydCgTolerance, integ.threads(), delta);
    const double moved = lloyd_move(eval, sites);
    ++result.iterations;
    for (std::size_t i = 0; i < sites.size(); ++i) {
      trial[i] = weights[i] + (stepped ? delta[i] : 0.0);
    }
    detail::evaluate_cells(integ, sites, trial, true, eval);
    const double smallest = detail::min_cell_mass(eval);
    if (smallest > kKeepMinMass * target &&
        detail::max_relative_error(eval, target) < kKeepMaxError) {
      weights.swap(trial);
    } else if (smallest > kResolveFromStep * target) {
      weights.swap(trial);
      solve(kLloydTolerance, kLloydCgTolerance, kLloydNewtonSteps, /*evaluated=*/true);
    } else {
      solve(kLloydTolerance, kLloydCgTolerance, kLloydNewtonSteps);
    }
    done = result.iterations;
    poll();
    if (moved < o.tolerance) break;
  }
  // Make the ordinary Voronoi cells of the result equal too (this needs no weights), then
  // solve the power weights of the moved sites from 0 (they stay close to 0).
  if (o.balance_passes > 0) {
    eval = CellEvaluation{};  // re-made by the final solve; the balancing needs the memory
    CellEvaluation voronoi;
    const auto b = detail::balance_voronoi(integ, sites, target, kBalanceTolerance,
                                           o.balance_passes, voronoi, poll);
    result.newton_steps += b.steps;
    done = result.iterations + 1;
    poll();
    std::fill(weights.begin(), weights.end(), 0.0);
  }
  solve(o.capacity_tolerance, std::min(1e-2, 0.1 * o.capacity_tolerance), kFinalNewtonSteps);
}

}  // namespace

StippleResult stipple(const DensityMap& density, const StippleOptions& options) {
  options.validate();
  if (!(density.total() > 0.0)) {
    throw Error("image", "no ink to stipple: the density is zero everywhere (an all-white image)");
  }
  const int w = density.width(), h = density.height();
  const double mean_density = density.total() / (static_cast<double>(w) * h);
  const CellIntegrator integ(density, kFloor * mean_density, detail::thread_count(options.threads));
  StippleResult result;
  report_progress(options.progress, kStage, 0.0);
  std::vector<Point> sites = detail::sample_points(density, options.count, options.seed);
  separate_duplicates(sites, w, h);

  CellEvaluation eval;
  const std::vector<double> zero(sites.size(), 0.0);
  switch (options.method) {
    case StippleMethod::kSample:
      detail::evaluate_cells(integ, sites, zero, false, eval);
      break;
    case StippleMethod::kWcvt:
      run_wcvt(integ, options, sites, eval, result);
      break;
    case StippleMethod::kCccvt:
      run_cccvt(integ, options, sites, eval, result);
      break;
  }
  const double mean = density.total() / static_cast<double>(sites.size());
  const Spread own = spread_of(eval, integ.floor(), mean);
  result.capacity_spread = own.std_over_mean;
  result.capacity_max = own.max_over_mean;
  if (options.method == StippleMethod::kCccvt) {
    CellEvaluation voronoi;
    detail::evaluate_cells(integ, sites, zero, false, voronoi);
    const Spread vor = spread_of(voronoi, integ.floor(), mean);
    result.voronoi_spread = vor.std_over_mean;
    result.voronoi_max = vor.max_over_mean;
  } else {
    result.voronoi_spread = own.std_over_mean;
    result.voronoi_max = own.max_over_mean;
  }
  result.points = std::move(sites);
  report_progress(options.progress, kStage, 1.0);
  return result;
}

}  // namespace scribble
