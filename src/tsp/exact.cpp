// Held-Karp dynamic programming (Held & Karp 1962; Bellman 1962) for tiny instances.
#include "tsp/exact.hpp"

#include <cstddef>
#include <limits>

namespace scribble::detail {

std::vector<int> exact_tour(int n, const Metric& d) {
  std::vector<int> order;
  if (n <= 3) {
    for (int i = 0; i < n; ++i) order.push_back(i);
    return order;
  }
  // Paths from city n-1 through the cities of `mask` (subset of 0..n-2) ending at j.
  const int m = n - 1;
  const std::size_t full = std::size_t{1} << m;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(full * m, inf);
  std::vector<signed char> from(full * m, -1);
  for (int j = 0; j < m; ++j) cost[(std::size_t{1} << j) * m + j] = d(m, j);
  for (std::size_t mask = 1; mask < full; ++mask) {
    for (int j = 0; j < m; ++j) {
      if (!(mask & (std::size_t{1} << j))) continue;
      const double c = cost[mask * m + j];
      if (c == inf) continue;
      for (int k = 0; k < m; ++k) {
        if (mask & (std::size_t{1} << k)) continue;
        const std::size_t next = mask | (std::size_t{1} << k);
        const double nc = c + d(j, k);
        if (nc < cost[next * m + k]) {
          cost[next * m + k] = nc;
          from[next * m + k] = static_cast<signed char>(j);
        }
      }
    }
  }
  double best = inf;
  int last = 0;
  for (int j = 0; j < m; ++j) {
    const double c = cost[(full - 1) * m + j] + d(j, m);
    if (c < best) {
      best = c;
      last = j;
    }
  }
  std::size_t mask = full - 1;
  order.push_back(m);
  std::vector<int> path;
  for (int j = last; j >= 0;) {
    path.push_back(j);
    const int prev = from[mask * m + j];
    mask &= ~(std::size_t{1} << j);
    j = prev;
  }
  order.insert(order.end(), path.rbegin(), path.rend());
  return order;
}

}  // namespace scribble::detail
