// The multigrid-preconditioned CG behind the Newton solves: it must converge on mesh
// Laplacians of any size in few iterations, also with disconnected parts and isolated nodes.
#include "stipple/multigrid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace scribble::detail {
namespace {

// The Laplacian of a side x side grid whose couplings follow a density with white areas (1e-6,
// as the density floor makes them) and dark blobs, each jittered by up to 20%, plus `isolated`
// nodes with only a diagonal, and a second grid component when `two_parts`.
Eigen::SparseMatrix<double> grid_laplacian(int side, bool two_parts, int isolated) {
  const int parts = two_parts ? 2 : 1;
  const int n = parts * side * side + isolated;
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> diag(n, 0.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(0.8, 1.2);
  auto density = [side](int i) {
    const double x = (i % (side * side)) % side, y = (i % (side * side)) / side;
    const double d = std::sin(x * 25.0 / side) * std::cos(y * 17.0 / side);
    return 1e-6 + (d > 0 ? d * d : 0.0);
  };
  auto couple = [&](int i, int j) {
    const double c = 0.5 * (density(i) + density(j)) * jitter(rng);
    t.emplace_back(i, j, -c);
    t.emplace_back(j, i, -c);
    diag[i] += c, diag[j] += c;
  };
  for (int p = 0; p < parts; ++p) {
    const int base = p * side * side;
    for (int y = 0; y < side; ++y) {
      for (int x = 0; x < side; ++x) {
        const int i = base + y * side + x;
        if (x + 1 < side) couple(i, i + 1);
        if (y + 1 < side) couple(i, i + side);
      }
    }
  }
  for (int k = parts * side * side; k < n; ++k) diag[k] = 1.0;
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, diag[i]);
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

// A right-hand side in the range of A: zero mean on each grid part.
Eigen::VectorXd consistent_rhs(int side, bool two_parts, int isolated) {
  const int parts = two_parts ? 2 : 1;
  Eigen::VectorXd b(parts * side * side + isolated);
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  for (int i = 0; i < b.size(); ++i) b[i] = g(rng);
  for (int p = 0; p < parts; ++p) {
    auto seg = b.segment(p * side * side, side * side);
    seg.array() -= seg.mean();
  }
  return b;
}

TEST(Multigrid, ConvergesInFewIterationsAtEverySize) {
  for (int side : {10, 60, 250}) {
    const Eigen::SparseMatrix<double> a = grid_laplacian(side, false, 0);
    const Eigen::VectorXd b = consistent_rhs(side, false, 0);
    const Multigrid mg(a);
    Eigen::VectorXd x;
    const PcgResult r = solve_pcg(a, mg, b, 1e-6, 500, x);
    SCOPED_TRACE(side);
    EXPECT_TRUE(r.converged);
    EXPECT_LE((b - a * x).norm(), 1.01e-6 * b.norm());
    // Jacobi-preconditioned CG needs O(side) iterations here; multigrid stays low.
    EXPECT_LE(r.iterations, 80);
    if (side == 250) {
      EXPECT_GE(mg.levels(), 3);
    }
  }
}

// The products of large levels are split across threads; each row's sum keeps its order, so
// the solve is bit-identical for any thread count (3 splits unevenly), and a product is A x.
TEST(Multigrid, TheSolveDoesNotDependOnTheThreadCount) {
  const Eigen::SparseMatrix<double> a = grid_laplacian(250, false, 0);  // 62,500 rows
  const Eigen::VectorXd b = consistent_rhs(250, false, 0);
  Eigen::VectorXd y;
  multiply_symmetric(a, b, y, 2);
  EXPECT_LE((y - a * b).norm(), 1e-12 * (a * b).norm());
  Eigen::VectorXd one;
  const PcgResult r1 = solve_pcg(a, Multigrid(a, 1), b, 1e-6, 500, one);
  ASSERT_TRUE(r1.converged);
  for (int threads : {2, 3}) {
    Eigen::VectorXd many;
    const PcgResult r = solve_pcg(a, Multigrid(a, threads), b, 1e-6, 500, many);
    EXPECT_EQ(r.iterations, r1.iterations) << threads << " threads";
    EXPECT_TRUE(many == one) << threads << " threads";
  }
}

TEST(Multigrid, HandlesDisconnectedPartsAndIsolatedNodes) {
  const Eigen::SparseMatrix<double> a = grid_laplacian(40, true, 3);
  const Eigen::VectorXd b = consistent_rhs(40, true, 3);
  const Multigrid mg(a);
  Eigen::VectorXd x;
  const PcgResult r = solve_pcg(a, mg, b, 1e-6, 500, x);
  EXPECT_TRUE(r.converged);
  EXPECT_LE((b - a * x).norm(), 1.01e-6 * b.norm());
}

TEST(Multigrid, ZeroRightHandSideGivesZero) {
  const Eigen::SparseMatrix<double> a = grid_laplacian(5, false, 0);
  Eigen::VectorXd x;
  const PcgResult r = solve_pcg(a, Multigrid(a), Eigen::VectorXd::Zero(25), 1e-6, 10, x);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(x.norm(), 0.0);
}

}  // namespace
}  // namespace scribble::detail
