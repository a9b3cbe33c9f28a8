// Partition crossover of two tours (after Whitley, Hains & Howe's GPX): where two tours of the
// same cities differ, each connected part of their differences is taken from whichever tour is
// shorter there, as long as the result stays one cycle.
#pragma once

#include <vector>

#include "tsp/metric.hpp"

namespace scribble::detail {

struct Crossover {
  std::vector<int> order;     // the offspring tour
  std::vector<int> switched;  // cities where it takes `b`'s edges instead of `a`'s
  double gain = 0.0;          // length(a) - length(order), >= 0
};

// `a` and `b` visit the same n cities. The offspring starts as `a` and takes `b`'s edges in a
// part of the differences (a component of the edges in one tour only, or two or more such
// components linked by common paths) when that part is shorter in `b` and the result is still
// a single cycle. O(n log n).
Crossover partition_crossover(const std::vector<int>& a, const std::vector<int>& b,
                              const Metric& d);

}  // namespace scribble::detail
