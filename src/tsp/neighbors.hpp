// Candidate neighbour lists for the tour solver: the k nearest other points of every point.
#pragma once

#include <vector>

#include "scribble/geometry.hpp"

namespace scribble::detail {

// Flat n*k array: row i holds the k nearest points to i (Euclidean, nearest first, ties by
// index), padded with -1 when n - 1 < k. Balanced k-d tree, O(n log n) expected.
std::vector<int> nearest_neighbors(const std::vector<Point>& points, int k);

// Like nearest_neighbors, but each row first takes the `per_quadrant` nearest points in each
// of the four quadrants around the point (Johnson & McGeoch's quadrant neighbours: they
// connect clusters), then the nearest others up to k; sorted nearest first. A quadrant search
// examines at most 512 points, so a far or empty quadrant may contribute fewer. Rows are
// shared among `threads`; the lists do not depend on it.
std::vector<int> quadrant_neighbors(const std::vector<Point>& points, int k, int per_quadrant,
                                    int threads = 1);

// The rows of `nbr` (n rows of k, -1 padded) widened to k + extra: each row keeps its own
// entries and gains up to `extra` of the points that list it but are not in it, the nearest
// first (ties by index); rows sorted nearest first, -1 padded. Makes the lists closer to a
// symmetric neighbour graph, as Concorde's and LKH's are: a point at a cluster's rim that
// another cluster's points list can reach them back.
std::vector<int> with_reverse_neighbors(const std::vector<Point>& points,
                                        const std::vector<int>& nbr, int k, int extra);

}  // namespace scribble::detail
