// Semi-discrete optimal transport: power weights that give every cell the same mass.
#pragma once

#include <functional>
#include <vector>

#include "scribble/geometry.hpp"
#include "stipple/cells.hpp"

namespace scribble::detail {

struct WeightSolve {
  int steps = 0;           // Newton steps accepted
  int evaluations = 0;     // power diagrams built
  double max_error = 0.0;  // max_i |m_i - target| / target at the returned weights
};

// Damped Newton (Kitagawa, Merigot, Thibert 2019) on the concave dual of semi-discrete optimal
// transport: finds `weights` so that every power cell of `sites` holds `target` of
// rho + floor, to max relative error `tolerance`, in at most `max_steps` steps. Starts from the
// given weights (halved, at worst reset to 0, if some cell is empty there). Every accepted step
// keeps all masses above half their starting minimum and cuts the residual norm by (1 - alpha / 2).
// Each Newton direction is an inexact solve to relative residual `cg_tolerance` (the damping
// guards it; a loose one suits solves between Lloyd moves, which need no accuracy).
// On return `eval` holds the cells (with couplings) at the returned weights; with
// `evaluated`, it already holds them at the given weights on entry (saves a power diagram).
// `poll` (if set) runs before every step, so a cancellation can interrupt long solves.
// REQUIRES: distinct sites inside the image, sites.size() >= 1, target * n = integrator.total().
WeightSolve solve_weights(const CellIntegrator& integrator, const std::vector<Point>& sites,
                          std::vector<double>& weights, double target, double tolerance,
                          double cg_tolerance, int max_steps, CellEvaluation& eval,
                          bool evaluated = false, const std::function<void()>& poll = {});

// One undamped Newton step for the weights at `eval` (which must have couplings):
// weights + delta would give every cell `target` to first order. Returns false if the linear
// solve fails. `cg_tolerance`: relative residual of the inexact solve, on `threads` (the
// result does not depend on them).
bool weight_newton_step(const CellEvaluation& eval, double target, double cg_tolerance, int threads,
                        std::vector<double>& delta);

// Max_i |m_i - target| / target and min_i m_i of an evaluation.
double max_relative_error(const CellEvaluation& eval, double target);
double min_cell_mass(const CellEvaluation& eval);

// Newton projection of the sites onto ordinary Voronoi cells of equal mass (weights 0): each
// step moves the sites by the minimal-norm solution of J dx = target - m, with J the sparse
// n x 2n Jacobian of the Voronoi cell masses in the site positions
// (dm_i/dx_i = sum_j integral_{e_ij} rho (x - x_i) ds / |x_i - x_j|,
//  dm_i/dx_j = -integral_{e_ij} rho (x - x_j) ds / |x_i - x_j|), i.e. dx = J^T y with
// (J J^T) y = target - m solved by sparse LDL^T. Damped like solve_weights. Sites stay in the
// frame. On return `eval` holds the Voronoi cells (with couplings) of the returned sites.
WeightSolve balance_voronoi(const CellIntegrator& integrator, std::vector<Point>& sites,
                            double target, double tolerance, int max_steps, CellEvaluation& eval,
                            const std::function<void()>& poll = {});

}  // namespace scribble::detail
