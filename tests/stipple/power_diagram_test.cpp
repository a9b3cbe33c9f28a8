// The power diagram's filtered power test against CGAL's exact predicate, on random and on
// (nearly) degenerate configurations, and the adjacency it gives on a lattice.
#include "stipple/power_diagram.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stipple/cells.hpp"

namespace scribble::detail {
namespace {

// Four sites on one power circle (exactly degenerate) and tiny perturbations of them: the
// cases a floating-point filter with too small an error bound gets wrong.
TEST(PowerSide, AgreesWithTheExactPredicateNearDegeneracy) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int decided = 0, degenerate = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double scale = std::pow(10.0, std::floor(unit(rng) * 7.0) - 2.0);  // 0.01 .. 1e4
    const double cx = unit(rng) * 4 * scale, cy = unit(rng) * 4 * scale;
    // Integer points on a circle of radius 5 (3-4-5 triangles), shifted and scaled by a power
    // of two so that they stay exact; equal weights keep them on one power circle.
    const double s = std::ldexp(1.0, static_cast<int>(std::floor(std::log2(scale))));
    const double w = unit(rng) < 0.5 ? 0.0 : s * s * std::floor(unit(rng) * 8.0);
    const double ox = std::floor(cx / s) * s, oy = std::floor(cy / s) * s;
    WeightedSite p{{ox + 5 * s, oy}, w}, q{{ox + 3 * s, oy + 4 * s}, w};
    WeightedSite r{{ox - 4 * s, oy + 3 * s}, w}, t{{ox, oy - 5 * s}, w};
    const int kind = trial % 4;
    if (kind == 1) t.at.x = std::nextafter(t.at.x, INFINITY);
    if (kind == 2) {
      // Far from the origin, t rounded onto the circle: its power is a few units of roundoff,
      // so a plain evaluation in doubles gets the sign wrong about half of the time.
      const double far = 1000.0 * scale, a = unit(rng) * 6.283185307179586;
      for (WeightedSite* v : {&p, &q, &r}) v->at = {v->at.x + far, v->at.y + far};
      t.at = {ox + far + 5 * s * std::cos(a), oy + far + 5 * s * std::sin(a)};
    }
    if (kind == 3) {
      t.at = {ox + unit(rng) * 10 * s - 5 * s, oy + unit(rng) * 10 * s - 5 * s};
      t.weight = unit(rng) * s * s;
    }
    const int exact = exact_power_side(p, q, r, t);
    ASSERT_EQ(power_side(p, q, r, t), exact) << "trial " << trial << " scale " << scale;
    if (kind == 0) {
      EXPECT_EQ(exact, 0);
    }
    (exact == 0 ? degenerate : decided) += 1;
  }
  EXPECT_GT(degenerate, 4000);  // the exactly degenerate cases did reach the exact fallback
  EXPECT_GT(decided, 8000);
}

// A square lattice with equal weights: every cell is a square, with exactly four neighbours
// inside (co-circular quadruples everywhere: the triangulation picks one diagonal of each).
TEST(PowerNeighbors, LatticeCellsHaveTheirFourSideNeighbours) {
  std::vector<Point> sites;
  const int k = 30;
  for (int y = 0; y < k; ++y) {
    for (int x = 0; x < k; ++x) sites.push_back({x + 0.5, y + 0.5});
  }
  const Adjacency adj = power_neighbors(sites, std::vector<double>(sites.size(), 0.0));
  for (int i = 0; i < k * k; ++i) {
    ASSERT_TRUE(adj.visible[i]);
    const int x = i % k, y = i / k;
    int sides = 0;
    for (int m = adj.offsets[i]; m < adj.offsets[i + 1]; ++m) {
      const int j = adj.neighbors[m];
      const int dx = std::abs(j % k - x), dy = std::abs(j / k - y);
      ASSERT_LE(std::max(dx, dy), 1) << i << " " << j;
      sides += dx + dy == 1;
    }
    EXPECT_EQ(sides, (x > 0) + (x < k - 1) + (y > 0) + (y < k - 1));
  }
}

// Mean |area difference| of the cells clipped to the frame, from two adjacencies.
double cell_difference(const std::vector<Point>& sites, const std::vector<double>& weights,
                       const Adjacency& a, const Adjacency& b, double w, double h) {
  std::vector<Point> pa, pb;
  std::vector<int> la, lb;
  ClipScratch scratch;
  const auto area = [](const std::vector<Point>& p) {
    double s = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Point& u = p[k];
      const Point& v = p[(k + 1) % p.size()];
      s += 0.5 * (u.x * v.y - v.x * u.y);
    }
    return s;
  };
  double sum = 0.0;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const int s = static_cast<int>(i);
    clip_cell(s, sites, weights, a, w, h, pa, la, scratch);
    clip_cell(s, sites, weights, b, w, h, pb, lb, scratch);
    sum += std::abs(area(pa) - area(pb));
  }
  return sum / static_cast<double>(sites.size());
}

// From 50,000 sites the lists come from two halves triangulated apart: the cells clipped to the
// frame are those of the whole triangulation, the same for any thread count -- also when one
// heavy site's cell reaches across the cut (the halves cannot tell, and the whole set is
// triangulated at once).
TEST(PowerNeighbors, TwoHalvesGiveTheCellsOfTheWholeTriangulation) {
  const double w = 400.0, h = 300.0;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(0.0, w), uy(0.0, h), uw(0.0, 1.0);
  std::vector<Point> sites(60000);
  std::vector<double> weights(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i) {
    sites[i] = {ux(rng), uy(rng)};
    weights[i] = uw(rng) * (w * h / static_cast<double>(sites.size()));
  }
  for (int heavy = 0; heavy < 2; ++heavy) {
    if (heavy == 1) {
      sites[7] = {0.9 * w, 0.5 * h};
      weights[7] = 0.5 * w * w;  // its cell covers most of the frame
    }
    SCOPED_TRACE(heavy);
    const Adjacency whole = power_neighbors(sites, weights);
    EXPECT_EQ(split_power_neighbors(sites, weights, w, h, 1).has_value(), heavy == 0);
    const Adjacency one = power_neighbors(sites, weights, w, h, 1);
    const Adjacency two = power_neighbors(sites, weights, w, h, 2);
    EXPECT_EQ(one.offsets, two.offsets);
    EXPECT_EQ(one.neighbors, two.neighbors);
    EXPECT_EQ(one.visible, whole.visible);
    EXPECT_LT(cell_difference(sites, weights, whole, one, w, h), 1e-9);
  }
}

}  // namespace
}  // namespace scribble::detail
