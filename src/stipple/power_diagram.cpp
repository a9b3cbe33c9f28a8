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
#include <optional>
#include <utility>

#include "core/parallel.hpp"
#include "stipple/cells.hpp"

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

namespace {

// The regular triangulation of sites[ids[k]] (in that order: sites come spatially coherent --
// the sampler walks a Hilbert curve and Lloyd moves are small -- so inserting them in order
// with the previous vertex as the hint is as fast as CGAL's own spatial sort, and does not
// depend on CGAL's process-wide random state); vertex info = the site's index.
void triangulate(const std::vector<Point>& sites, const std::vector<double>& weights,
                 const std::vector<int>& ids, Regular& rt) {
  Regular::Face_handle hint;
  for (const int i : ids) {
    const auto v =
        rt.insert(WeightedPoint(Traits::Point_2(sites[i].x, sites[i].y), weights[i]), hint);
    if (v != Regular::Vertex_handle()) {
      v->info() = i;
      hint = v->face();
    }
  }
}

// Sorted lists (the cells' rounding does not depend on how CGAL stores the triangulation) from
// edges, each listed at both its ends.
Adjacency from_edges(int n, std::vector<std::pair<int, int>>& edges, std::vector<char> visible) {
  Adjacency adj;
  adj.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  for (const auto& [a, b] : edges) ++adj.offsets[a + 1], ++adj.offsets[b + 1];
  for (int i = 0; i < n; ++i) adj.offsets[i + 1] += adj.offsets[i];
  adj.neighbors.resize(static_cast<std::size_t>(adj.offsets[n]));
  std::vector<int> fill(adj.offsets.begin(), adj.offsets.end() - 1);
  for (const auto& [a, b] : edges) adj.neighbors[fill[a]++] = b, adj.neighbors[fill[b]++] = a;
  std::vector<std::pair<int, int>>().swap(edges);
  // Sorted and without repeats (both halves may list an edge across the cut), in place.
  int kept = 0;
  for (int i = 0; i < n; ++i) {
    const auto first = adj.neighbors.begin() + adj.offsets[i];
    const auto last = adj.neighbors.begin() + adj.offsets[i + 1];
    std::sort(first, last);
    const int start = kept;
    for (auto it = first; it != last; ++it) {
      if (it == first || *it != *(it - 1)) adj.neighbors[kept++] = *it;
    }
    adj.offsets[i] = start;
  }
  adj.offsets[n] = kept;
  adj.neighbors.resize(static_cast<std::size_t>(kept));
  adj.visible = std::move(visible);
  return adj;
}

Adjacency whole_triangulation(const std::vector<Point>& sites, const std::vector<double>& weights) {
  const int n = static_cast<int>(sites.size());
  std::vector<int> ids(sites.size());
  for (int i = 0; i < n; ++i) ids[i] = i;
  Regular rt;
  triangulate(sites, weights, ids, rt);
  std::vector<char> visible(sites.size(), 0);
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) {
    visible[v->info()] = 1;
  }
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * static_cast<std::size_t>(rt.number_of_vertices()));
  for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e) {
    const auto f = e->first;
    edges.emplace_back(f->vertex(Regular::cw(e->second))->info(),
                       f->vertex(Regular::ccw(e->second))->info());
  }
  return from_edges(n, edges, std::move(visible));
}

// ---- Two halves at once ---------------------------------------------------------------------
// From kSplitSites sites the triangulation is built as two halves, on two threads: the sites
// split at the median x (ties by index), each half triangulated with the other half's sites
// within a band of the cut as ghosts. What the cells need is each site's power cell inside the
// frame. A site's cell in its half contains its true cell; they are equal inside the frame
// when no site the half lacks has lower power anywhere in the half's cell there: checked at the
// orthogonal circles of its faces (the cell's corners) against bounds per strip of rows (see
// FarSide), and where those do not decide (a corner near the cut, a cell open to the outside),
// at the corners of the cell clipped to the frame, against the missing sites themselves. The
// lists are then the union of both halves' (an extra neighbour's bisector does not cut the
// true cell). When a check fails, a wider band is tried, then the whole set is triangulated at
// once, so the cells never depend on the split, and the split never on the thread count.
constexpr std::size_t kSplitSites = 50000;
// Ghost bands tried, in mean site spacings: the wider one for the large cells of light areas
// near the cut. Not 4 first: on the A4 job's final stippling (camera, 287,000 points, light
// cells at the cut) every 4-spacing split failed its check and was redone at 16, while 16
// instead of 4 costs ~5 % more where 4 holds (0.27 s against 0.26 s a diagram).
constexpr double kBands[] = {16.0, 64.0};
constexpr double kScanFactor = 4.0;  // site-by-site checks allowed, per site of the half
constexpr double kSlack = 1e-9;      // relative margin of the checks (the rest is degenerate)

// The sites a half lacks, in strips of rows. A far site q lies at dq = |q.x - edge| >= 0
// beyond the band's far edge, so from a point p inside the band (gap = its distance to the
// edge) its power is |p - q|^2 - w_q >= gap^2 + dy^2 + dq^2 - w_q: a strip's largest
// w_q - dq^2 bounds all its sites at once (distant heavy sites of a light area do not count).
struct FarSide {
  double edge = 0.0;   // x of the band's far edge
  double sign = 1.0;   // +1: the far side lies at x >= edge, -1: at x <= edge
  double strip = 1.0;  // strip height
  std::vector<std::vector<WeightedSite>> strips;  // by y; each nearest the edge first
  std::vector<double> reach;                      // per strip: max w_q - dq^2
  std::vector<double> weight;                     // per strip: max w_q
  double max_reach = -INFINITY, max_weight = -INFINITY;

  void add(const WeightedSite& q) {
    const std::size_t s =
        std::min(strips.size() - 1, static_cast<std::size_t>(std::max(0.0, q.at.y / strip)));
    strips[s].push_back(q);
    const double dq = sign * (q.at.x - edge);
    reach[s] = std::max(reach[s], q.weight - dq * dq);
    weight[s] = std::max(weight[s], q.weight);
    max_reach = std::max(max_reach, reach[s]);
    max_weight = std::max(max_weight, weight[s]);
  }
};

// Whether every far site q has power |p - q|^2 - w_q above `power` at p, by the strips'
// bounds; with a `budget`, site by site in the strips the bound does not clear (at most
// `budget` sites looked at in all).
bool lowest_power(const FarSide& far, Point p, double power, double* budget = nullptr) {
  // Inside the band |p.x - q.x| >= gap + dq; beyond its edge (a large cell) only dy counts.
  const double gap = far.sign * (far.edge - p.x);
  const bool inside = gap >= 0.0;
  const double g2 = inside ? gap * gap : 0.0;
  const auto clear = [&](double d2, double w) {
    return d2 - w - power > kSlack * (d2 + std::abs(w) + std::abs(power)) + 1e-300;
  };
  const int n = static_cast<int>(far.strips.size());
  const int home = std::clamp(static_cast<int>(p.y / far.strip), 0, n - 1);
  for (int dir : {1, -1}) {
    for (int s = dir > 0 ? home : home - 1; s >= 0 && s < n; s += dir) {
      const double y0 = s * far.strip, y1 = y0 + far.strip;
      const double dy = p.y < y0 ? y0 - p.y : (p.y > y1 ? p.y - y1 : 0.0);
      const double d2 = g2 + dy * dy;
      if (s != home && s != home - 1 && clear(d2, inside ? far.max_reach : far.max_weight)) break;
      if (far.strips[s].empty() || clear(d2, inside ? far.reach[s] : far.weight[s])) continue;
      if (budget == nullptr) return false;
      for (const WeightedSite& q : far.strips[s]) {
        const double dq = far.sign * (q.at.x - far.edge);
        if (inside && clear(d2 + dq * dq, q.weight)) continue;
        if (--*budget < 0.0) return false;
        const double ex = q.at.x - p.x, ey = q.at.y - p.y;
        if (!clear(ex * ex + ey * ey, q.weight)) return false;
      }
    }
  }
  return true;
}

// Orthogonal circle of three weighted sites: the centre c with equal power r2 to all three.
// False when they are (nearly) collinear.
bool orthogonal_circle(const WeightedPoint& p, const WeightedPoint& q, const WeightedPoint& r,
                       Point& c, double& r2) {
  const double bx = q.x() - p.x(), by = q.y() - p.y(), cx = r.x() - p.x(), cy = r.y() - p.y();
  const double bb = bx * bx + by * by - q.weight() + p.weight();
  const double cc = cx * cx + cy * cy - r.weight() + p.weight();
  const double det = 2.0 * (bx * cy - by * cx);
  if (!(std::abs(det) > 1e-12 * (bx * bx + by * by + cx * cx + cy * cy))) return false;
  const double ux = (cy * bb - by * cc) / det, uy = (bx * cc - cx * bb) / det;
  c = {p.x() + ux, p.y() + uy};
  r2 = ux * ux + uy * uy - p.weight();
  return std::isfinite(r2);
}

struct Half {
  int side = 0;          // owns the sites i with side_of[i] == side
  std::vector<int> ids;  // its sites and ghosts, ascending
  FarSide far;
  std::vector<std::pair<int, int>> edges;  // those with a site it owns
  bool ok = false;
};

// One half: the edges at the sites it owns, or false when a cell could not be shown
// to be the whole triangulation's inside the frame.
bool half_stars(const std::vector<Point>& sites, const std::vector<double>& weights, double width,
                double height, const std::vector<char>& side_of, Half& half,
                std::vector<char>& visible) {
  Regular rt;
  triangulate(sites, weights, half.ids, rt);
  if (rt.dimension() < 2) return false;
  const auto owned = [&](Regular::Vertex_handle v) {
    return !rt.is_infinite(v) && side_of[v->info()] == half.side;
  };
  // Sites with a cell corner the bound from the band does not clear, or a cell open outward.
  std::vector<Regular::Vertex_handle> undecided;
  for (auto f = rt.all_faces_begin(); f != rt.all_faces_end(); ++f) {
    Point c;
    double r2;
    if (!rt.is_infinite(f) &&
        orthogonal_circle(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point(), c,
                          r2) &&
        lowest_power(half.far, c, r2)) {
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      if (owned(f->vertex(k))) undecided.push_back(f->vertex(k));
    }
  }
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) {
    if (owned(v)) visible[v->info()] = 1;
  }
  half.edges.reserve(3 * half.ids.size());
  for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e) {
    const auto a = e->first->vertex(Regular::cw(e->second));
    const auto b = e->first->vertex(Regular::ccw(e->second));
    if (owned(a) || owned(b)) half.edges.emplace_back(a->info(), b->info());
  }
  const auto by_site = [](Regular::Vertex_handle a, Regular::Vertex_handle b) {
    return a->info() < b->info();
  };
  std::sort(undecided.begin(), undecided.end(), by_site);
  undecided.erase(std::unique(undecided.begin(), undecided.end()), undecided.end());
  double budget = kScanFactor * static_cast<double>(half.ids.size());
  std::vector<int> star;
  std::vector<Point> polygon;
  std::vector<int> labels;
  ClipScratch scratch;
  for (const Regular::Vertex_handle v : undecided) {
    const int i = v->info();
    star.clear();
    auto e = rt.incident_vertices(v);
    const auto e0 = e;
    do {
      if (!rt.is_infinite(e)) star.push_back(e->info());
    } while (++e != e0);
    std::sort(star.begin(), star.end());
    clip_cell(i, sites, weights, star, width, height, polygon, labels, scratch);
    for (const Point& p : polygon) {
      const double dx = p.x - sites[i].x, dy = p.y - sites[i].y;
      if (!lowest_power(half.far, p, dx * dx + dy * dy - weights[i], &budget)) {
        return false;
      }
    }
  }
  return true;
}

std::optional<Adjacency> split_with_band(const std::vector<Point>& sites,
                                         const std::vector<double>& weights, double width,
                                         double height, int threads, double spacings) {
  const int n = static_cast<int>(sites.size());
  std::vector<int> by_x(sites.size());
  for (int i = 0; i < n; ++i) by_x[i] = i;
  std::nth_element(by_x.begin(), by_x.begin() + n / 2, by_x.end(), [&](int a, int b) {
    return sites[a].x < sites[b].x || (sites[a].x == sites[b].x && a < b);
  });
  std::vector<char> right(sites.size(), 1);
  for (int k = 0; k < n / 2; ++k) right[by_x[k]] = 0;
  const double cut = sites[by_x[n / 2]].x;
  const double band = spacings * std::sqrt(width * height / n);
  if (!(band > 0.0) || !std::isfinite(band)) return std::nullopt;

  // Half h owns the sites with right == h and has the other side's within the band as ghosts.
  Half halves[2];
  halves[1].side = 1;
  for (Half& h : halves) {
    FarSide& f = h.far;
    f.sign = h.side == 0 ? 1.0 : -1.0;
    f.edge = cut + f.sign * band;
    f.strip = band;
    const std::size_t strips = static_cast<std::size_t>(std::ceil(height / band)) + 1;
    f.strips.resize(strips);
    f.reach.assign(strips, -INFINITY);
    f.weight.assign(strips, -INFINITY);
  }
  for (int i = 0; i < n; ++i) {
    const int side = right[i];
    halves[side].ids.push_back(i);
    Half& other = halves[1 - side];
    if (std::abs(sites[i].x - cut) < band) {
      other.ids.push_back(i);
    } else {
      other.far.add({sites[i], weights[i]});
    }
  }
  for (Half& h : halves) {
    for (auto& strip : h.far.strips) {
      std::sort(strip.begin(), strip.end(), [&](const WeightedSite& a, const WeightedSite& b) {
        return h.far.sign * a.at.x < h.far.sign * b.at.x;
      });
    }
  }
  std::vector<char> visible(sites.size(), 0);  // each half writes its own sites' flags
  parallel_chunks(2, thread_count(threads, 2), [&](int, std::size_t begin, std::size_t end) {
    for (std::size_t h = begin; h < end; ++h) {
      halves[h].ok = half_stars(sites, weights, width, height, right, halves[h], visible);
    }
  });
  if (!halves[0].ok || !halves[1].ok) return std::nullopt;
  std::vector<std::pair<int, int>>& edges = halves[0].edges;
  edges.insert(edges.end(), halves[1].edges.begin(), halves[1].edges.end());
  std::vector<std::pair<int, int>>().swap(halves[1].edges);
  return from_edges(n, edges, std::move(visible));
}

}  // namespace

std::optional<Adjacency> split_power_neighbors(const std::vector<Point>& sites,
                                               const std::vector<double>& weights, double width,
                                               double height, int threads) {
  for (const double spacings : kBands) {
    if (auto adj = split_with_band(sites, weights, width, height, threads, spacings)) return adj;
  }
  return std::nullopt;
}

Adjacency power_neighbors(const std::vector<Point>& sites, const std::vector<double>& weights,
                          double width, double height, int threads) {
  if (sites.size() >= kSplitSites && width > 0.0 && height > 0.0) {
    if (std::optional<Adjacency> adj =
            split_power_neighbors(sites, weights, width, height, threads)) {
      return std::move(*adj);
    }
  }
  return whole_triangulation(sites, weights);
}

}  // namespace scribble::detail
