// Plain aggregation: nodes are grouped into aggregates along strong couplings (in index order,
// which follows the sites' Hilbert order, so aggregates are compact patches of ~7 cells); the
// prolongation is piecewise constant over the aggregates and the coarse matrix the Galerkin
// product P^T A P, i.e. the sum of the couplings between two aggregates. (Smoothing the
// prolongation, as smoothed aggregation does, halved the iterations but its sparse products
// cost more than it saved: 160,000 points, camera.png, 34.2 s against 32.9 s.) The V-cycle uses
// damped Jacobi before and after (the same sweeps, so the cycle is symmetric, as CG needs) and a
// dense Cholesky factor at the coarsest level, regularised because a Laplacian is singular
// along the constants.
#include "stipple/multigrid.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"

namespace scribble::detail {

struct Multigrid::Level {
  const Eigen::SparseMatrix<double>* given = nullptr;  // the finest level's, else `owned`
  Eigen::SparseMatrix<double> owned;
  const Eigen::SparseMatrix<double>& a() const { return given != nullptr ? *given : owned; }
  Eigen::VectorXd inv_diag;
  std::vector<int> aggregate;  // of each node, in the next coarser level
  int coarse_size = 0;
};

struct Multigrid::Coarsest {
  Eigen::LLT<Eigen::MatrixXd> llt;
};

namespace {

constexpr double kStrength = 0.08;  // |a_ij| >= kStrength sqrt(a_ii a_jj): a strong coupling
constexpr double kSmootherDamping = 2.0 / 3.0;
constexpr int kSmootherSweeps = 1;
constexpr int kCoarsestSize = 500;
constexpr int kMaxLevels = 25;
// Rows per thread below which a product stays on one thread (starting a thread costs about
// what 20,000 rows of a Laplacian do).
constexpr std::size_t kRowsPerThread = 20000;

Eigen::VectorXd inverse_diagonal(const Eigen::SparseMatrix<double>& a) {
  Eigen::VectorXd d = a.diagonal();
  double largest = 0.0;
  for (int i = 0; i < d.size(); ++i) largest = std::max(largest, d[i]);
  for (int i = 0; i < d.size(); ++i)
    d[i] = d[i] > 0.0 ? 1.0 / d[i] : (largest > 0 ? 1.0 / largest : 1.0);
  return d;
}

// Aggregate of every node; returns the number of aggregates.
int aggregate(const Eigen::SparseMatrix<double>& a, std::vector<int>& agg) {
  const int n = static_cast<int>(a.rows());
  const Eigen::VectorXd diag = a.diagonal();
  // Strong neighbours per node (a is symmetric: column j lists the couplings of node j).
  std::vector<int> offsets(n + 1, 0), strong;
  strong.reserve(a.nonZeros());
  for (int j = 0; j < n; ++j) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, j); it; ++it) {
      const int i = static_cast<int>(it.row());
      if (i != j && std::abs(it.value()) >= kStrength * std::sqrt(std::abs(diag[i] * diag[j]))) {
        strong.push_back(i);
      }
    }
    offsets[j + 1] = static_cast<int>(strong.size());
  }
  agg.assign(n, -1);
  int count = 0;
  // 1. A node whose strong neighbours are all free starts an aggregate with them.
  for (int i = 0; i < n; ++i) {
    if (agg[i] >= 0) continue;
    bool free = true;
    for (int k = offsets[i]; k < offsets[i + 1] && free; ++k) free = agg[strong[k]] < 0;
    if (!free) continue;
    agg[i] = count;
    for (int k = offsets[i]; k < offsets[i + 1]; ++k) agg[strong[k]] = count;
    ++count;
  }
  // 2. Left-over nodes join an aggregate of a strong neighbour from step 1.
  const std::vector<int> first = agg;
  for (int i = 0; i < n; ++i) {
    if (agg[i] >= 0) continue;
    for (int k = offsets[i]; k < offsets[i + 1]; ++k) {
      if (first[strong[k]] >= 0) {
        agg[i] = first[strong[k]];
        break;
      }
    }
  }
  // 3. Anything still free (no strong couplings) is an aggregate of its own.
  for (int i = 0; i < n; ++i) {
    if (agg[i] < 0) agg[i] = count++;
  }
  return count;
}

// P^T A P for the piecewise-constant P of `agg`: the couplings summed per pair of aggregates,
// assembled column by column with a dense accumulator (no triplet list: at 10^6 points of the
// balancing's distance-2 Laplacian that list alone would be ~300 MB).
Eigen::SparseMatrix<double> galerkin(const Eigen::SparseMatrix<double>& a,
                                     const std::vector<int>& agg, int count) {
  // The fine columns of each aggregate.
  std::vector<int> start(static_cast<std::size_t>(count) + 1, 0), members(agg.size());
  for (int g : agg) ++start[g + 1];
  for (int c = 0; c < count; ++c) start[c + 1] += start[c];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int j = 0; j < static_cast<int>(agg.size()); ++j) members[fill[agg[j]]++] = j;

  Eigen::SparseMatrix<double> coarse(count, count);
  coarse.reserve(a.nonZeros() / 4);  // a guess; insertBack grows it
  std::vector<double> sum(static_cast<std::size_t>(count), 0.0);
  std::vector<char> seen(static_cast<std::size_t>(count), 0);
  std::vector<int> touched;
  for (int c = 0; c < count; ++c) {
    touched.clear();
    for (int k = start[c]; k < start[c + 1]; ++k) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(a, members[k]); it; ++it) {
        const int r = agg[it.row()];
        if (!seen[r]) seen[r] = 1, touched.push_back(r);
        sum[r] += it.value();
      }
    }
    std::sort(touched.begin(), touched.end());
    coarse.startVec(c);
    for (int r : touched) {
      coarse.insertBack(r, c) = sum[r];
      sum[r] = 0.0;
      seen[r] = 0;
    }
  }
  coarse.finalize();
  coarse.makeCompressed();
  return coarse;
}

}  // namespace

void multiply_symmetric(const Eigen::SparseMatrix<double>& a, const Eigen::VectorXd& x,
                        Eigen::VectorXd& y, int threads) {
  const std::size_t n = static_cast<std::size_t>(a.cols());
  y.resize(a.rows());
  const int chunks = std::clamp(static_cast<int>(n / kRowsPerThread), 1, std::max(1, threads));
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* value = a.valuePtr();
  const int* nnz = a.innerNonZeroPtr();  // null when compressed
  parallel_chunks(n, chunks, [&](int, std::size_t begin, std::size_t end) {
    for (std::size_t j = begin; j < end; ++j) {
      const int k0 = outer[j], k1 = nnz != nullptr ? k0 + nnz[j] : outer[j + 1];
      double sum = 0.0;
      for (int k = k0; k < k1; ++k) sum += value[k] * x[inner[k]];
      y[static_cast<Eigen::Index>(j)] = sum;
    }
  });
}

Multigrid::Multigrid(const Eigen::SparseMatrix<double>& a, int threads)
    : threads_(std::max(1, threads)) {
  levels_.push_back({&a, {}, inverse_diagonal(a), {}, 0});
  while (levels_.back().a().rows() > kCoarsestSize &&
         static_cast<int>(levels_.size()) < kMaxLevels) {
    Level& fine = levels_.back();
    std::vector<int> agg;
    const int count = aggregate(fine.a(), agg);
    if (count >= 0.9 * static_cast<double>(fine.a().rows())) break;  // no longer coarsening
    Eigen::SparseMatrix<double> coarse = galerkin(fine.a(), agg, count);
    fine.aggregate = std::move(agg);
    fine.coarse_size = count;
    Eigen::VectorXd inv = inverse_diagonal(coarse);
    levels_.push_back({nullptr, std::move(coarse), std::move(inv), {}, 0});
  }
  // Dense Cholesky of the coarsest matrix plus a relative 1e-10 on the diagonal (its kernel).
  Eigen::MatrixXd dense(levels_.back().a());
  double scale = 0.0;
  for (int i = 0; i < dense.rows(); ++i) scale = std::max(scale, dense(i, i));
  for (int i = 0; i < dense.rows(); ++i) dense(i, i) += 1e-10 * (scale > 0.0 ? scale : 1.0);
  coarsest_ = std::make_unique<Coarsest>();
  coarsest_->llt.compute(dense);
}

Multigrid::~Multigrid() = default;

int Multigrid::levels() const { return static_cast<int>(levels_.size()); }

Eigen::VectorXd Multigrid::cycle(const Eigen::VectorXd& b) const { return cycle(0, b); }

Eigen::VectorXd Multigrid::cycle(std::size_t l, const Eigen::VectorXd& b) const {
  if (l + 1 == levels_.size()) return coarsest_->llt.solve(b);
  const Level& level = levels_[l];
  Eigen::VectorXd x = kSmootherDamping * level.inv_diag.cwiseProduct(b);
  Eigen::VectorXd ax;
  for (int s = 1; s < kSmootherSweeps; ++s) {
    multiply_symmetric(level.a(), x, ax, threads_);
    x += kSmootherDamping * level.inv_diag.cwiseProduct(b - ax);
  }
  multiply_symmetric(level.a(), x, ax, threads_);
  const Eigen::VectorXd residual = b - ax;
  Eigen::VectorXd restricted = Eigen::VectorXd::Zero(level.coarse_size);
  for (int i = 0; i < residual.size(); ++i) restricted[level.aggregate[i]] += residual[i];
  const Eigen::VectorXd coarse = cycle(l + 1, restricted);
  for (int i = 0; i < x.size(); ++i) x[i] += coarse[level.aggregate[i]];
  for (int s = 0; s < kSmootherSweeps; ++s) {
    multiply_symmetric(level.a(), x, ax, threads_);
    x += kSmootherDamping * level.inv_diag.cwiseProduct(b - ax);
  }
  return x;
}

PcgResult solve_pcg(const Eigen::SparseMatrix<double>& a, const Multigrid& multigrid,
                    const Eigen::VectorXd& b, double tolerance, int max_iterations,
                    Eigen::VectorXd& x) {
  PcgResult out;
  x = Eigen::VectorXd::Zero(b.size());
  const double b_norm = b.norm();
  if (!(b_norm > 0.0)) {
    out.converged = true;
    return out;
  }
  Eigen::VectorXd r = b;
  Eigen::VectorXd z = multigrid.cycle(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  Eigen::VectorXd ap;
  while (out.iterations < max_iterations) {
    multiply_symmetric(a, p, ap, multigrid.threads());
    const double pap = p.dot(ap);
    if (!(pap > 0.0) || !(rz > 0.0)) break;
    const double alpha = rz / pap;
    x += alpha * p;
    r -= alpha * ap;
    ++out.iterations;
    out.relative_residual = r.norm() / b_norm;
    if (out.relative_residual <= tolerance) {
      out.converged = true;
      break;
    }
    z = multigrid.cycle(r);
    const double rz_next = r.dot(z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  out.converged = out.converged && x.allFinite();
  return out;
}

}  // namespace scribble::detail
