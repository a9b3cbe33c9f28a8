// Starting tours for the local search.
#pragma once

#include <vector>

#include "scribble/geometry.hpp"
#include "tsp/metric.hpp"

namespace scribble::detail {

// Greedy edge matching (the "greedy" heuristic of Bentley 1992 / Johnson & McGeoch): candidate
// edges from the nearest few of each neighbour row `nbr` (n*k, sorted nearest first) in order
// of length, each taken unless it gives a city degree 3 or closes a cycle; the fragments are then
// joined the same way over their endpoints' nearest endpoints, round after round, and the last path
// is closed. Requires n >= 3 distinct points. Returns a tour as a city order.
std::vector<int> greedy_tour(const std::vector<Point>& points, const Metric& d,
                             const std::vector<int>& nbr, int k);

}  // namespace scribble::detail
