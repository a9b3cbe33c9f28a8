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
  // `threads` (>= 1) share each product with a large level's matrix; the result does not
  // depend on it.
  explicit Multigrid(const Eigen::SparseMatrix<double>& a, int threads = 1);
  ~Multigrid();

  // One symmetric V-cycle for A x = b from x = 0 (a symmetric positive definite operator).
  Eigen::VectorXd cycle(const Eigen::VectorXd& b) const;
  int levels() const;
  int threads() const { return threads_; }

 private:
  struct Level;
  std::vector<Level> levels_;
  struct Coarsest;
  std::unique_ptr<Coarsest> coarsest_;
  int threads_ = 1;
  Eigen::VectorXd cycle(std::size_t level, const Eigen::VectorXd& b) const;
};

struct PcgResult {
  bool converged = false;
  int iterations = 0;
  double relative_residual = 0.0;  // |b - A x| / |b|
};

// Solves A x = b (b summing to ~0 on each component) to |b - A x| <= tolerance |b|, from x = 0,
// by CG preconditioned with `multigrid` of A, on its threads. Deterministic for any thread
// count: every sum is taken in the same order.
// y = A x for a symmetric A (both triangles stored): row i is column i, so each y_i is one
// column's dot product with x, in the column's order; rows are split across `threads` when
// there are enough of them.
void multiply_symmetric(const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& x,
                        Eigen::VectorXd& y, int threads);

PcgResult solve_pcg(const Eigen::SparseMatrix<double>& a, const Multigrid& multigrid,
                    const Eigen::VectorXd& b, double tolerance, int max_iterations,
                    Eigen::VectorXd& x);

}  // namespace scribble::detail
