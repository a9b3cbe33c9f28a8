// Power-diagram adjacency from CGAL's Regular_triangulation_2 (exact predicates, inexact
// constructions). The dual of the regular triangulation is the power diagram (Aurenhammer
// 1987), so its edges are exactly the pairs of sites whose power cells share an edge. This is
// the only translation unit of the stipple stage that includes CGAL.
// CGAL 5.5 has no static filter for the power test (it goes straight to interval arithmetic,
// which switches the FPU rounding mode on every call: 13 % of an A4 job's samples). We
// add one in Shewchuk's style (1997, "Adaptive precision floating-point arithmetic and fast
// robust geometric predicates"): the determinant in doubles with an a-priori error bound, and
// CGAL's exact predicate when the sign is not certain, so the triangulation is unchanged.
#include "stipple/power_diagram.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace scribble::detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using WeightedPoint = Kernel::Weighted_point_2;

// Bound on the rounding error of the determinant below, relative to its permanent (the same
// sum with every term's absolute value). The differences, the lifts (with the weight
// difference), the 2x2 minors, the products and the sum contribute about 13 units of
// roundoff; 24 leaves room for the second-order terms and the permanent's own rounding.
constexpr double kPowerTestBound = 24.0 * std::numeric_limits<double>::epsilon() / 2.0;
// Below this permanent the bound could be lost to underflow: decide exactly.
constexpr double kTinyPermanent = 1e-150;

// Sign of CGAL's power test of t against the power circle of (p, q, r) when doubles decide it
// for certain, else 0 (CGAL's own predicate then decides).
int filtered_power_sign(const WeightedPoint& p, const WeightedPoint& q, const WeightedPoint& r,
                        const WeightedPoint& t) {
  const double tx = t.x(), ty = t.y(), tw = t.weight();
  const double ax = p.x() - tx, ay = p.y() - ty, aw = p.weight() - tw;
  const double bx = q.x() - tx, by = q.y() - ty, bw = q.weight() - tw;
  const double cx = r.x() - tx, cy = r.y() - ty, cw = r.weight() - tw;
  const double alift = ax * ax + ay * ay - aw, amag = ax * ax + ay * ay + std::abs(aw);
  const double blift = bx * bx + by * by - bw, bmag = bx * bx + by * by + std::abs(bw);
  const double clift = cx * cx + cy * cy - cw, cmag = cx * cx + cy * cy + std::abs(cw);
  const double bc = bx * cy - cx * by, bc_abs = std::abs(bx * cy) + std::abs(cx * by);
  const double ac = ax * cy - cx * ay, ac_abs = std::abs(ax * cy) + std::abs(cx * ay);
  const double ab = ax * by - bx * ay, ab_abs = std::abs(ax * by) + std::abs(bx * ay);
  const double det = alift * bc - blift * ac + clift * ab;
  const double permanent = amag * bc_abs + bmag * ac_abs + cmag * ab_abs;
  if (!(permanent > kTinyPermanent) || !std::isfinite(permanent) || !std::isfinite(det)) return 0;
  const double bound = kPowerTestBound * permanent;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return 0;
}

// Epick with the filtered power test; everything else is CGAL's.
struct Traits : Kernel {
  struct Power_side_of_oriented_power_circle_2 : Kernel::Power_side_of_oriented_power_circle_2 {
    using Exact = Kernel::Power_side_of_oriented_power_circle_2;
    using Exact::operator();
    CGAL::Oriented_side operator()(const WeightedPoint& p, const WeightedPoint& q,
                                   const WeightedPoint& r, const WeightedPoint& t) const {
      const int sign = filtered_power_sign(p, q, r, t);
      if (sign != 0) return sign > 0 ? CGAL::ON_POSITIVE_SIDE : CGAL::ON_NEGATIVE_SIDE;
      return Exact::operator()(p, q, r, t);
    }
  };
  Power_side_of_oriented_power_circle_2 power_side_of_oriented_power_circle_2_object() const {
    return {};
  }
};

using VertexBase =
    CGAL::Triangulation_vertex_base_with_info_2<int, Traits,
                                                CGAL::Regular_triangulation_vertex_base_2<Traits>>;
using FaceBase = CGAL::Regular_triangulation_face_base_2<Traits>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Regular = CGAL::Regular_triangulation_2<Traits, Tds>;

WeightedPoint cgal_point(const WeightedSite& s) {
  return WeightedPoint(Traits::Point_2(s.at.x, s.at.y), s.weight);
}

}  // namespace

int power_side(const WeightedSite& p, const WeightedSite& q, const WeightedSite& r,
               const WeightedSite& t) {
  return static_cast<int>(Traits().power_side_of_oriented_power_circle_2_object()(
      cgal_point(p), cgal_point(q), cgal_point(r), cgal_point(t)));
}

int exact_power_side(const WeightedSite& p, const WeightedSite& q, const WeightedSite& r,
                     const WeightedSite& t) {
  return static_cast<int>(Kernel().power_side_of_oriented_power_circle_2_object()(
      cgal_point(p), cgal_point(q), cgal_point(r), cgal_point(t)));
}

Adjacency power_neighbors(const std::vector<Point>& sites, const std::vector<double>& weights) {
  const int n = static_cast<int>(sites.size());
  // Sites come in a spatially coherent order (the sampler walks a Hilbert curve and Lloyd
  // moves are small), so inserting them in order with the previous vertex as the hint is as
  // fast as CGAL's own spatial sort, and does not depend on CGAL's process-wide random state.
  Regular rt;
  Regular::Face_handle hint;
  for (int i = 0; i < n; ++i) {
    const auto v =
        rt.insert(WeightedPoint(Traits::Point_2(sites[i].x, sites[i].y), weights[i]), hint);
    if (v != Regular::Vertex_handle()) {
      v->info() = i;
      hint = v->face();
    }
  }

  Adjacency adj;
  adj.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  adj.visible.assign(sites.size(), 0);
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) {
    adj.visible[v->info()] = 1;
  }
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * static_cast<std::size_t>(rt.number_of_vertices()));
  for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e) {
    const auto f = e->first;
    const int a = f->vertex(Regular::cw(e->second))->info();
    const int b = f->vertex(Regular::ccw(e->second))->info();
    edges.emplace_back(a, b);
    ++adj.offsets[a + 1];
    ++adj.offsets[b + 1];
  }
  for (int i = 0; i < n; ++i) adj.offsets[i + 1] += adj.offsets[i];
  adj.neighbors.resize(static_cast<std::size_t>(adj.offsets[n]));
  std::vector<int> fill(adj.offsets.begin(), adj.offsets.end() - 1);
  for (const auto& [a, b] : edges) {
    adj.neighbors[fill[a]++] = b;
    adj.neighbors[fill[b]++] = a;
  }
  // Sorted lists: the cells' rounding does not depend on how CGAL stores the triangulation.
  for (int i = 0; i < n; ++i) {
    std::sort(adj.neighbors.begin() + adj.offsets[i], adj.neighbors.begin() + adj.offsets[i + 1]);
  }
  return adj;
}

}  // namespace scribble::detail
