// Power-diagram adjacency behind a CGAL-free interface (CGAL stays in power_diagram.cpp).
#pragma once

#include <optional>
#include <vector>

#include "scribble/geometry.hpp"

namespace scribble::detail {

// Neighbour lists in compressed form: the neighbours of site i are
// neighbors[offsets[i] .. offsets[i + 1]).
struct Adjacency {
  std::vector<int> offsets;    // size n + 1
  std::vector<int> neighbors;  // each adjacent pair appears in both lists
  std::vector<char> visible;   // 0 for hidden sites (empty power cell), 1 otherwise
};

// Sites i, j are neighbours when their power cells (power distance |x - p_i|^2 - w_i) share an
// edge in the plane: the edges of CGAL's regular triangulation. Hidden sites (empty power
// cells) and all but one of a set of coincident sites get no neighbours. Exact predicates, so
// collinear and duplicate input is handled. O(n log n) expected. Given the frame [0, width] x
// [0, height] that the cells are clipped to (sites inside it), from 50,000 sites the lists are
// built from two halves on `threads` (power_diagram.cpp): then pairs whose cells meet only
// outside the frame may be missing, and pairs whose cells do not meet may be listed (their
// bisectors do not cut the clipped cells). The result does not depend on `threads`.
// REQUIRES: weights.size() == sites.size().
Adjacency power_neighbors(const std::vector<Point>& sites, const std::vector<double>& weights,
                          double width = 0.0, double height = 0.0, int threads = 1);
// The two halves' lists alone (power_neighbors uses them from 50,000 sites), or nothing when
// they cannot be shown to give the whole triangulation's cells inside the frame.
std::optional<Adjacency> split_power_neighbors(const std::vector<Point>& sites,
                                               const std::vector<double>& weights, double width,
                                               double height, int threads);

// A site with its power weight (power distance |x - at|^2 - weight).
struct WeightedSite {
  Point at;
  double weight = 0.0;
};

// The power test the triangulation uses: the sign (+1 / 0 / -1) of the orientation-corrected
// power of site t with respect to the power circle of p, q, r (CGAL's
// power_side_of_oriented_power_circle_2), from a floating-point filter with an exact fallback.
int power_side(const WeightedSite& p, const WeightedSite& q, const WeightedSite& r,
               const WeightedSite& t);
// The same by CGAL's own predicate alone (interval filter, then exact): the reference.
int exact_power_side(const WeightedSite& p, const WeightedSite& q, const WeightedSite& r,
                     const WeightedSite& t);

}  // namespace scribble::detail
