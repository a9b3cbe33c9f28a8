// k-nearest-neighbour lists with an implicit balanced k-d tree (Bentley 1975; Friedman,
// Bentley & Finkel 1977): the index array is split at the median of the wider side, the
// median element stores its split axis, queries descend near side first.
#include "tsp/neighbors.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "core/parallel.hpp"

namespace scribble::detail {

namespace {

constexpr int kLeaf = 8;
constexpr int kQuadrantBudget = 512;   // points a quadrant query may examine
constexpr int kRowsPerThread = 20000;  // below this many rows a thread costs more than it saves

// Orders points by their distance to points[from], ties by index: the order of every row.
struct NearerTo {
  const std::vector<Point>& points;
  int from;
  double d2(int j) const {
    const double dx = points[j].x - points[from].x, dy = points[j].y - points[from].y;
    return dx * dx + dy * dy;
  }
  bool operator()(int a, int b) const {
    const double da = d2(a), db = d2(b);
    return da < db || (da == db && a < b);
  }
};

class KdTree {
 public:
  explicit KdTree(const std::vector<Point>& points)
      : p_(points), idx_(points.size()), axis_(points.size(), 0) {
    for (std::size_t i = 0; i < idx_.size(); ++i) idx_[i] = static_cast<int>(i);
    build(0, static_cast<int>(idx_.size()));
  }

  // The k nearest to point q (excluding q itself), written to out[0..k), -1 padded. With
  // quadrant 0..3, only points in that quadrant around q: the four partition the plane
  // minus q (0: dx > 0, dy >= 0; 1: dx <= 0, dy > 0; 2: dx < 0, dy <= 0; 3: dx >= 0, dy < 0).
  void query(int q, int k, int* out, int quadrant = -1) {
    best_d_.assign(static_cast<std::size_t>(k), std::numeric_limits<double>::infinity());
    best_i_.assign(static_cast<std::size_t>(k), -1);
    k_ = k;
    q_ = q;
    quadrant_ = quadrant;
    // A quadrant can be empty (hull points, collinear sets): bound the points examined so
    // such queries stay O(kQuadrantBudget) instead of scanning the tree.
    budget_ = quadrant < 0 ? std::numeric_limits<int>::max() : kQuadrantBudget;
    search(0, static_cast<int>(idx_.size()));
    for (int i = 0; i < k; ++i) out[i] = best_i_[i];
  }

 private:
  double coord(int i, int axis) const { return axis == 0 ? p_[i].x : p_[i].y; }

  void build(int lo, int hi) {
    if (hi - lo <= kLeaf) return;
    double x0 = p_[idx_[lo]].x, x1 = x0, y0 = p_[idx_[lo]].y, y1 = y0;
    for (int i = lo + 1; i < hi; ++i) {
      const Point& p = p_[idx_[i]];
      x0 = std::min(x0, p.x);
      x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y);
      y1 = std::max(y1, p.y);
    }
    const int axis = (y1 - y0) > (x1 - x0) ? 1 : 0;
    const int mid = lo + (hi - lo) / 2;
    std::nth_element(idx_.begin() + lo, idx_.begin() + mid, idx_.begin() + hi, [&](int a, int b) {
      const double ca = coord(a, axis), cb = coord(b, axis);
      return ca < cb || (ca == cb && a < b);
    });
    axis_[mid] = static_cast<std::uint8_t>(axis);
    build(lo, mid);
    build(mid + 1, hi);
  }

  bool in_quadrant(double dx, double dy) const {
    switch (quadrant_) {
      case 0:
        return dx > 0 && dy >= 0;
      case 1:
        return dx <= 0 && dy > 0;
      case 2:
        return dx < 0 && dy <= 0;
      case 3:
        return dx >= 0 && dy < 0;
      default:
        return true;
    }
  }
  // Whether the quadrant admits coordinates below (side 0) or above (side 1) q's on `axis`.
  bool quadrant_allows(int axis, int side) const {
    if (quadrant_ < 0) return true;
    const bool x_positive = quadrant_ == 0 || quadrant_ == 3;
    const bool y_positive = quadrant_ == 0 || quadrant_ == 1;
    const bool positive = axis == 0 ? x_positive : y_positive;
    return side == 1 ? positive : !positive;
  }

  void consider(int i) {
    if (i == q_) return;
    const double dx = p_[i].x - p_[q_].x, dy = p_[i].y - p_[q_].y;
    if (!in_quadrant(dx, dy)) return;
    const double d = dx * dx + dy * dy;
    int s = k_ - 1;
    if (d > best_d_[s] || (d == best_d_[s] && best_i_[s] >= 0 && i > best_i_[s])) return;
    while (s > 0 && (d < best_d_[s - 1] || (d == best_d_[s - 1] && i < best_i_[s - 1]))) {
      best_d_[s] = best_d_[s - 1];
      best_i_[s] = best_i_[s - 1];
      --s;
    }
    best_d_[s] = d;
    best_i_[s] = i;
  }

  void search(int lo, int hi) {
    if (budget_ <= 0) return;
    if (hi - lo <= kLeaf) {
      budget_ -= hi - lo;
      for (int i = lo; i < hi; ++i) consider(idx_[i]);
      return;
    }
    --budget_;
    const int mid = lo + (hi - lo) / 2;
    const int m = idx_[mid];
    const int axis = axis_[mid];
    consider(m);
    const double diff = coord(q_, axis) - coord(m, axis);
    // The left side holds coordinates <= the split, the right side >= it. When the split is
    // below q the left side lies below q: useless to a quadrant that needs them above.
    if (diff > 0.0 && !quadrant_allows(axis, 0)) {
      search(mid + 1, hi);
      return;
    }
    if (diff < 0.0 && !quadrant_allows(axis, 1)) {
      search(lo, mid);
      return;
    }
    const bool left_first = diff < 0.0;
    if (left_first) {
      search(lo, mid);
    } else {
      search(mid + 1, hi);
    }
    if (diff * diff <= best_d_[k_ - 1]) {
      if (left_first) {
        search(mid + 1, hi);
      } else {
        search(lo, mid);
      }
    }
  }

  const std::vector<Point>& p_;
  std::vector<int> idx_;
  std::vector<std::uint8_t> axis_;
  std::vector<double> best_d_;
  std::vector<int> best_i_;
  int k_ = 0;
  int q_ = 0;
  int quadrant_ = -1;
  int budget_ = 0;
};

}  // namespace

std::vector<int> quadrant_neighbors(const std::vector<Point>& points, int k, int per_quadrant,
                                    int threads) {
  const int n = static_cast<int>(points.size());
  std::vector<int> out(static_cast<std::size_t>(n) * static_cast<std::size_t>(k), -1);
  if (n < 2 || k <= 0) return out;
  const KdTree built(points);
  // Rows are independent: each thread queries its own copy of the tree (queries keep state).
  const int chunks = std::clamp(n / kRowsPerThread, 1, std::max(1, threads));
  parallel_chunks(
      static_cast<std::size_t>(n), chunks, [&](int, std::size_t begin, std::size_t end) {
        KdTree tree = built;
        std::vector<int> nearest(static_cast<std::size_t>(k)),
            quad(static_cast<std::size_t>(per_quadrant));
        std::vector<int> row;
        for (int i = static_cast<int>(begin); i < static_cast<int>(end); ++i) {
          row.clear();
          for (int q = 0; q < 4 && per_quadrant > 0; ++q) {
            tree.query(i, per_quadrant, quad.data(), q);
            for (int j : quad) {
              if (j >= 0) row.push_back(j);
            }
          }
          tree.query(i, k, nearest.data());
          for (int j : nearest) {
            if (static_cast<int>(row.size()) >= k) break;
            if (j >= 0 && std::find(row.begin(), row.end(), j) == row.end()) row.push_back(j);
          }
          std::sort(row.begin(), row.end(), NearerTo{points, i});
          row.resize(std::min<std::size_t>(row.size(), static_cast<std::size_t>(k)));
          std::copy(row.begin(), row.end(), out.begin() + static_cast<std::ptrdiff_t>(i) * k);
        }
      });
  return out;
}

std::vector<int> with_reverse_neighbors(const std::vector<Point>& points,
                                        const std::vector<int>& nbr, int k, int extra) {
  const int n = static_cast<int>(points.size());
  const int add = std::max(extra, 0);
  const int wide = k + add;
  std::vector<int> out(static_cast<std::size_t>(n) * static_cast<std::size_t>(wide), -1);
  if (n == 0 || k <= 0) return out;
  // Who lists whom, as compressed rows: the points listing i are by[start[i]..start[i + 1]).
  std::vector<std::size_t> start(static_cast<std::size_t>(n) + 1, 0);
  for (int j : nbr) {
    if (j >= 0) ++start[static_cast<std::size_t>(j) + 1];
  }
  for (int i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<int> by(start[n]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (int i = 0; i < n; ++i) {
    for (int s = 0; s < k; ++s) {
      const int j = nbr[static_cast<std::size_t>(i) * k + s];
      if (j >= 0) by[fill[j]++] = i;
    }
  }
  std::vector<int> row;
  for (int i = 0; i < n; ++i) {
    const int* own = nbr.data() + static_cast<std::size_t>(i) * k;
    const int own_len = static_cast<int>(std::find(own, own + k, -1) - own);
    const NearerTo nearer{points, i};
    row.clear();
    for (std::size_t r = start[i]; r < start[i + 1]; ++r) {
      if (std::find(own, own + own_len, by[r]) == own + own_len) row.push_back(by[r]);
    }
    const auto kept = row.begin() + std::min<std::ptrdiff_t>(add, std::ssize(row));
    std::partial_sort(row.begin(), kept, row.end(), nearer);
    row.erase(kept, row.end());
    row.insert(row.end(), own, own + own_len);
    std::sort(row.begin(), row.end(), nearer);
    std::copy(row.begin(), row.end(), out.begin() + static_cast<std::ptrdiff_t>(i) * wide);
  }
  return out;
}

std::vector<int> nearest_neighbors(const std::vector<Point>& points, int k) {
  const int n = static_cast<int>(points.size());
  std::vector<int> out(static_cast<std::size_t>(n) * static_cast<std::size_t>(k), -1);
  if (n < 2 || k <= 0) return out;
  KdTree tree(points);
  for (int i = 0; i < n; ++i) tree.query(i, k, out.data() + static_cast<std::size_t>(i) * k);
  return out;
}

}  // namespace scribble::detail
