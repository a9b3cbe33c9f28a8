// The final uncrossing pass of Euclidean tours.
#pragma once

#include <vector>

#include "scribble/geometry.hpp"
#include "tsp/array_tour.hpp"

namespace scribble::detail {

// Removes every proper crossing between tour edges by 2-opt moves (each strictly shortens a
// Euclidean tour, so this terminates). Grid of edge samples; O(n) per round for even spreads.
void uncross(const std::vector<Point>& points, ArrayTour& tour);

}  // namespace scribble::detail
