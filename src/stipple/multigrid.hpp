// Conjugate gradients preconditioned by aggregation algebraic multigrid (plain aggregation as in
// Vanek, Mandel, Brezina 1996, without the smoothing) for the graph Laplacians of the stippling
// Newton solves. Jacobi-preconditioned
// CG needs O(sqrt n) iterations on a mesh Laplacian (1,000+ at 160,000 points); one V-cycle
// per iteration makes the count almost independent of n.
#pragma once

#include <Eigen/SparseCore>
#include <memory>
#include <vector>

namespace scribble::detail {

// The multigrid hierarchy of one symmetric positive semi-definite matrix whose kernel is the
// constants on each connected component (both triangles stored). Refers to `a` (not a copy,
// which at 10^6 points would be ~100-250 MB): `a` must outlive the hierarchy.
class Multigrid {
 public:
  explicit Multigrid(const Eigen::SparseMatrix<double>& a);
  ~Multigrid();

  // One symmetric V-cycle for A x = b from x = 0 (a symmetric positive definite operator).
  Eigen::VectorXd cycle(const Eigen::VectorXd& b) const;
  int levels() const;

 private:
  struct Level;
  std::vector<Level> levels_;
  struct Coarsest;
  std::unique_ptr<Coarsest> coarsest_;
  Eigen::VectorXd cycle(std::size_t level, const Eigen::VectorXd& b) const;
};

struct PcgResult {
  bool converged = false;
  int iterations = 0;
  double relative_residual = 0.0;  // |b - A x| / |b|
};

// Solves A x = b (b summing to ~0 on each component) to |b - A x| <= tolerance |b|, from x = 0,
// by CG preconditioned with `multigrid` of A. Deterministic: no threads, fixed order.
PcgResult solve_pcg(const Eigen::SparseMatrix<double>& a, const Multigrid& multigrid,
                    const Eigen::VectorXd& b, double tolerance, int max_iterations,
                    Eigen::VectorXd& x);

}  // namespace scribble::detail
