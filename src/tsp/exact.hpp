// Exact tours for tiny instances.
#pragma once

#include <vector>

#include "tsp/metric.hpp"

namespace scribble::detail {

constexpr int kExactMaxCities = 12;

// Optimal tour by Held-Karp dynamic programming, O(2^n n^2). REQUIRES: n <= kExactMaxCities.
std::vector<int> exact_tour(int n, const Metric& d);

}  // namespace scribble::detail
