// Damped Newton for the power weights of semi-discrete optimal transport (capacity-constrained
// power diagrams: Aurenhammer, Hoffmann, Aronov 1998; de Goes et al. 2012 "Blue noise through
// optimal transport"; the damping rule and its convergence proof: Kitagawa, Merigot, Thibert
// 2019). The Jacobian of the cell masses in the weights is the density-weighted graph Laplacian
// of the power diagram, off-diagonals -integral_{e_ij} rho ds / (2 |x_i - x_j|); it is singular
// along constants (weights are defined up to one): multigrid-preconditioned CG solves it as
// it is, and the sparse LDL^T fallback pins one weight.
#include "stipple/transport.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "stipple/multigrid.hpp"

namespace scribble::detail {
namespace {

constexpr int kMaxPcgIterations = 500;  // typically 3-30 (multigrid.hpp)

double residual_norm(const CellEvaluation& eval, double target) {
  double s = 0.0;
  for (const auto& c : eval.cells) s += (c.mass - target) * (c.mass - target);
  return std::sqrt(s);
}

double max_error(const CellEvaluation& eval, double target) {
  double e = 0.0;
  for (const auto& c : eval.cells) e = std::max(e, std::abs(c.mass - target));
  return e / target;
}

double min_mass(const CellEvaluation& eval) {
  double m = INFINITY;
  for (const auto& c : eval.cells) m = std::min(m, c.mass);
  return m;
}

// Solves A x = b for a symmetric positive semi-definite A whose kernel is the constants
// (b sums to ~0). Multigrid-preconditioned conjugate gradients first (an inexact Newton step is
// enough: the line search guards it); if CG stalls, sparse LDL^T with one unknown pinned. A
// holds both triangles.
bool solve_laplacian(Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& b, double cg_tolerance,
                     int threads, Eigen::VectorXd& x) {
  const int n = static_cast<int>(a.rows());
  {
    // b sums to ~0, not 0 (the cell integrals round): its mean is outside A's range and sets a
    // floor under the reachable residual, which the final solve's tight CG hit (then LDL^T:
    // 2.3 s serial at 287,000 points). Without it, the same x up to that floor.
    const Eigen::VectorXd centred = b.array() - b.mean();
    const Multigrid multigrid(a, threads);
    if (solve_pcg(a, multigrid, centred, cg_tolerance, kMaxPcgIterations, x).converged) {
      return true;
    }
  }
  int pin = 0;
  for (int i = 1; i < n; ++i) {
    if (a.coeff(i, i) > a.coeff(pin, pin)) pin = i;
  }
  if (!(a.coeff(pin, pin) > 0.0)) return false;
  a.coeffRef(pin, pin) *= 2.0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt(a);
  if (ldlt.info() != Eigen::Success) return false;
  x = ldlt.solve(b);
  return ldlt.info() == Eigen::Success && x.allFinite();
}

// Newton direction: solves L delta = target - m with L the coupling Laplacian, delta pinned to 0
// at the site with the largest diagonal. Returns false if the factorisation fails.
bool newton_direction(const CellEvaluation& eval, double target, double cg_tolerance, int threads,
                      Eigen::VectorXd& delta) {
  const int n = static_cast<int>(eval.cells.size());
  std::vector<double> diag(eval.cells.size(), 0.0);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(eval.couplings.size() + eval.cells.size());
  for (const auto& c : eval.couplings) {
    diag[c.i] += c.value;
    diag[c.j] += c.value;
    triplets.emplace_back(c.i, c.j, -c.value);
    triplets.emplace_back(c.j, c.i, -c.value);
  }
  const double largest = *std::max_element(diag.begin(), diag.end());
  if (!(largest > 0.0)) return false;
  for (int i = 0; i < n; ++i) {
    // A cell without couplings (cannot happen when every mass is positive) gets a diagonal.
    triplets.emplace_back(i, i, diag[i] > 0.0 ? diag[i] : largest);
  }
  Eigen::SparseMatrix<double> hessian(n, n);
  hessian.setFromTriplets(triplets.begin(), triplets.end());
  std::vector<Eigen::Triplet<double>>().swap(triplets);  // not needed while solving
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < n; ++i) rhs[i] = target - eval.cells[i].mass;
  return solve_laplacian(hessian, rhs, cg_tolerance, threads, delta);
}

}  // namespace

bool weight_newton_step(const CellEvaluation& eval, double target, double cg_tolerance, int threads,
                        std::vector<double>& delta) {
  Eigen::VectorXd d;
  if (!newton_direction(eval, target, cg_tolerance, threads, d)) return false;
  delta.assign(d.data(), d.data() + d.size());
  return true;
}

double max_relative_error(const CellEvaluation& eval, double target) {
  return max_error(eval, target);
}

double min_cell_mass(const CellEvaluation& eval) { return min_mass(eval); }

namespace {

// KMT damping shared by the weight and the position Newton solves: alpha = 1, 1/2, 1/4, ...
// down to min_alpha; `evaluate_trial(alpha)` fills `trial_eval` for the step scaled by alpha,
// which is accepted when every cell keeps at least `keep` and the residual norm drops by
// (1 - alpha / 2). Returns whether a step was accepted.
template <typename EvaluateTrial>
bool damped_step(const CellEvaluation& eval, double target, double keep, double min_alpha,
                 CellEvaluation& trial_eval, WeightSolve& out, EvaluateTrial&& evaluate_trial) {
  const double norm = residual_norm(eval, target);
  for (double alpha = 1.0; alpha > min_alpha; alpha *= 0.5) {
    evaluate_trial(alpha);
    ++out.evaluations;
    if (min_mass(trial_eval) >= keep &&
        residual_norm(trial_eval, target) <= (1.0 - 0.5 * alpha) * norm) {
      return true;
    }
  }
  return false;
}

}  // namespace

WeightSolve solve_weights(const CellIntegrator& integrator, const std::vector<Point>& sites,
                          std::vector<double>& weights, double target, double tolerance,
                          double cg_tolerance, int max_steps, CellEvaluation& eval, bool evaluated,
                          const std::function<void()>& poll) {
  WeightSolve out;
  const std::size_t n = sites.size();
  if (!evaluated) {
    evaluate_cells(integrator, sites, weights, true, eval);
    ++out.evaluations;
  }
  // A warm start from moved sites can hide a cell; weights 0 (the Voronoi diagram of distinct
  // sites) never do, so shrink towards them until every cell has mass.
  const double empty = 1e-12 * target;
  for (int k = 0; k < 5 && !(min_mass(eval) > empty); ++k) {
    for (auto& w : weights) w = k < 4 ? 0.5 * w : 0.0;
    evaluate_cells(integrator, sites, weights, true, eval);
    ++out.evaluations;
  }
  out.max_error = max_error(eval, target);
  if (n < 2) return out;
  const double keep = 0.5 * std::min(min_mass(eval), target);
  std::vector<double> trial(n);
  CellEvaluation trial_eval;
  Eigen::VectorXd delta;
  while (out.max_error > tolerance && out.steps < max_steps) {
    if (poll) poll();
    // Inexact Newton: the linear solve only needs to be a little better than the target.
    if (!newton_direction(eval, target, cg_tolerance, integrator.threads(), delta)) break;
    const bool accepted = damped_step(eval, target, keep, 1e-6, trial_eval, out, [&](double alpha) {
      for (std::size_t i = 0; i < n; ++i) trial[i] = weights[i] + alpha * delta[i];
      evaluate_cells(integrator, sites, trial, true, trial_eval);
    });
    if (!accepted) break;
    weights.swap(trial);
    std::swap(eval, trial_eval);
    ++out.steps;
    out.max_error = max_error(eval, target);
  }
  return out;
}

WeightSolve balance_voronoi(const CellIntegrator& integrator, std::vector<Point>& sites,
                            double target, double tolerance, int max_steps, CellEvaluation& eval,
                            const std::function<void()>& poll) {
  WeightSolve out;
  const int n = static_cast<int>(sites.size());
  const std::vector<double> zero(sites.size(), 0.0);
  evaluate_cells(integrator, sites, zero, true, eval);
  ++out.evaluations;
  out.max_error = max_error(eval, target);
  if (n < 2) return out;
  const double keep = 0.5 * std::min(min_mass(eval), target);
  const double xmax = std::nextafter(static_cast<double>(integrator.width()), 0.0);
  const double ymax = std::nextafter(static_cast<double>(integrator.height()), 0.0);
  std::vector<Point> trial(sites.size());
  CellEvaluation trial_eval;
  while (out.max_error > tolerance && out.steps < max_steps) {
    if (poll) poll();
    // The balancing holds the most memory of the stippling (~1.5 KB per point): every
    // intermediate is freed as soon as the next one is built.
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(8 * eval.couplings.size());
    for (const auto& c : eval.couplings) {
      const Point xi = sites[c.i], xj = sites[c.j];
      const double gix = (c.moment.x - c.line * xi.x) / c.distance;
      const double giy = (c.moment.y - c.line * xi.y) / c.distance;
      const double gjx = (c.moment.x - c.line * xj.x) / c.distance;
      const double gjy = (c.moment.y - c.line * xj.y) / c.distance;
      triplets.emplace_back(c.i, 2 * c.i, gix);
      triplets.emplace_back(c.i, 2 * c.i + 1, giy);
      triplets.emplace_back(c.i, 2 * c.j, -gjx);
      triplets.emplace_back(c.i, 2 * c.j + 1, -gjy);
      triplets.emplace_back(c.j, 2 * c.j, gjx);
      triplets.emplace_back(c.j, 2 * c.j + 1, gjy);
      triplets.emplace_back(c.j, 2 * c.i, -gix);
      triplets.emplace_back(c.j, 2 * c.i + 1, -giy);
    }
    Eigen::SparseMatrix<double> jac(n, 2 * n);
    jac.setFromTriplets(triplets.begin(), triplets.end());
    std::vector<Eigen::Triplet<double>>().swap(triplets);
    Eigen::VectorXd step;
    {
      // 1^T J = 0 (moving sites keeps the total): J J^T has the constants as its kernel.
      Eigen::SparseMatrix<double> normal = jac * Eigen::SparseMatrix<double>(jac.transpose());
      Eigen::VectorXd rhs(n), y;
      for (int i = 0; i < n; ++i) rhs[i] = target - eval.cells[i].mass;
      if (!solve_laplacian(normal, rhs, std::min(1e-2, 0.1 * tolerance), integrator.threads(), y)) {
        break;
      }
      step = jac.transpose() * y;
    }
    jac = Eigen::SparseMatrix<double>();
    const bool accepted = damped_step(eval, target, keep, 1e-4, trial_eval, out, [&](double alpha) {
      for (int i = 0; i < n; ++i) {
        trial[i] = {std::clamp(sites[i].x + alpha * step[2 * i], 0.0, xmax),
                    std::clamp(sites[i].y + alpha * step[2 * i + 1], 0.0, ymax)};
      }
      evaluate_cells(integrator, trial, zero, true, trial_eval);
    });
    if (!accepted) break;
    sites.swap(trial);
    std::swap(eval, trial_eval);
    ++out.steps;
    out.max_error = max_error(eval, target);
  }
  return out;
}

}  // namespace scribble::detail
