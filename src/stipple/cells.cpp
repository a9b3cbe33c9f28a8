// Exact integration of a pixel-constant density over convex polygons (power cells), by Green's
// theorem on row prefix sums, as in the row-span integration of Secord 2002 / de Goes et al.
// 2012 but over the contour: integral rho dA = contour integral F dy with
// F(x, y) = integral_0^x rho(t, y) dt; x- and y-moments use G = integral_0^x t rho dt and y F.
// Inside one pixel F is linear and G quadratic in x, so every piece of an edge between two
// pixel boundaries has a closed-form integral: exact, with partial pixels, no sampling.
// Cells are the image rectangle clipped by the power bisectors of the regular-triangulation
// neighbours (Sutherland-Hodgman on a convex polygon).
#include "stipple/cells.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parallel.hpp"

namespace scribble::detail {

CellIntegrator::CellIntegrator(const DensityMap& density, double floor, int threads)
    : density_(density),
      width_(density.width()),
      height_(density.height()),
      floor_(floor),
      total_(density.total() + floor * density.width() * density.height()),
      threads_(std::max(1, threads)) {}

void CellIntegrator::add_edge(Point a, Point b, CellSums& sums, LineSums* line) const {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  if (dy == 0.0 && line == nullptr) return;  // horizontal edges carry no F dy
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Next integer x (resp. y) the edge crosses, as a parameter t in (0, 1).
  double kx = 0.0, ky = 0.0, tx = kInf, ty = kInf;
  const double sx = dx > 0.0 ? 1.0 : -1.0;
  const double sy = dy > 0.0 ? 1.0 : -1.0;
  if (dx != 0.0) {
    kx = dx > 0.0 ? std::floor(a.x) + 1.0 : std::ceil(a.x) - 1.0;
    tx = (kx - a.x) / dx;
  }
  if (dy != 0.0) {
    ky = dy > 0.0 ? std::floor(a.y) + 1.0 : std::ceil(a.y) - 1.0;
    ty = (ky - a.y) / dy;
  }
  double t0 = 0.0;
  Point p0 = a;
  while (t0 < 1.0) {
    const double t1 = std::min({tx, ty, 1.0});
    if (t1 == tx) {
      kx += sx;
      tx = (kx - a.x) / dx;
    }
    if (t1 == ty) {
      ky += sy;
      ty = (ky - a.y) / dy;
    }
    const Point p1 = t1 >= 1.0 ? b : Point{a.x + t1 * dx, a.y + t1 * dy};
    t0 = t1;
    const double xm = 0.5 * (p0.x + p1.x);
    const double ym = 0.5 * (p0.y + p1.y);
    const int i = std::clamp(static_cast<int>(std::floor(xm)), 0, width_ - 1);
    const int j = std::clamp(static_cast<int>(std::floor(ym)), 0, height_ - 1);
    const double rho = density_.at(i, j) + floor_;
    const double ddx = p1.x - p0.x;
    const double ddy = p1.y - p0.y;
    if (ddy != 0.0) {
      const double fi = static_cast<double>(i);
      // Prefix sums up to the pixel's left side, floor included.
      const double p = density_.row_mass(j, 0.0, fi) + floor_ * fi;
      const double q = density_.row_moment_x(j, 0.0, fi) + 0.5 * floor_ * fi * fi;
      const double u0 = p0.x - fi, u1 = p1.x - fi, um = xm - fi;
      const double f_mid = p + um * rho;  // F is linear along the piece: midpoint is exact
      sums.mass += ddy * f_mid;
      // G = q + rho (x^2 - i^2) / 2 with x^2 - i^2 = u^2 + 2 i u; mean of u^2 over the piece.
      sums.mx += ddy * (q + 0.5 * rho * ((u0 * u0 + u0 * u1 + u1 * u1) / 3.0 + 2.0 * fi * um));
      // y F is a product of two linear functions: mean = ym F(xm) + dy dF / 12.
      sums.my += ddy * (ym * f_mid + ddy * rho * ddx / 12.0);
    }
    if (line != nullptr) {
      const double ds = rho * std::sqrt(ddx * ddx + ddy * ddy);
      line->mass += ds;
      line->mx += ds * xm;
      line->my += ds * ym;
    }
    p0 = p1;
  }
}

void clip_cell(int i, const std::vector<Point>& sites, const std::vector<double>& weights,
               const Adjacency& adjacency, double width, double height, std::vector<Point>& polygon,
               std::vector<int>& labels, ClipScratch& scratch) {
  if (!adjacency.visible[i]) {
    polygon.clear();
    labels.clear();
    return;
  }
  const auto first = adjacency.neighbors.begin() + adjacency.offsets[i];
  clip_cell(i, sites, weights,
            std::span<const int>(first, first + (adjacency.offsets[i + 1] - adjacency.offsets[i])),
            width, height, polygon, labels, scratch);
}

void clip_cell(int i, const std::vector<Point>& sites, const std::vector<double>& weights,
               std::span<const int> neighbours, double width, double height,
               std::vector<Point>& polygon, std::vector<int>& labels, ClipScratch& scratch) {
  polygon.assign({{0.0, 0.0}, {width, 0.0}, {width, height}, {0.0, height}});
  labels.assign(4, -1);
  std::vector<Point>& out_poly = scratch.polygon;
  std::vector<int>& out_labels = scratch.labels;
  std::vector<double>& value = scratch.value;
  const Point xi = sites[i];
  for (std::size_t k = 0; k < neighbours.size() && !polygon.empty(); ++k) {
    const int j = neighbours[k];
    const double dx = sites[j].x - xi.x, dy = sites[j].y - xi.y;
    // Power half-plane of i against j, relative to x_i: 2 p.d <= |d|^2 + w_i - w_j.
    const double c = dx * dx + dy * dy + weights[i] - weights[j];
    const std::size_t m = polygon.size();
    value.resize(m);
    bool any_out = false;
    for (std::size_t v = 0; v < m; ++v) {
      value[v] = 2.0 * ((polygon[v].x - xi.x) * dx + (polygon[v].y - xi.y) * dy) - c;
      any_out = any_out || value[v] > 0.0;
    }
    if (!any_out) continue;
    out_poly.clear();
    out_labels.clear();
    for (std::size_t v = 0; v < m; ++v) {
      const std::size_t w = v + 1 == m ? 0 : v + 1;
      const bool in_v = value[v] <= 0.0, in_w = value[w] <= 0.0;
      if (in_v) {
        out_poly.push_back(polygon[v]);
        out_labels.push_back(labels[v]);
      }
      if (in_v != in_w) {
        const double t = value[v] / (value[v] - value[w]);
        const Point x{polygon[v].x + t * (polygon[w].x - polygon[v].x),
                      polygon[v].y + t * (polygon[w].y - polygon[v].y)};
        out_poly.push_back(x);
        // Leaving the half-plane starts an edge on the bisector; entering resumes edge v.
        out_labels.push_back(in_v ? j : labels[v]);
      }
    }
    polygon.swap(out_poly);
    labels.swap(out_labels);
    if (polygon.size() < 3) polygon.clear();
  }
  if (polygon.empty()) labels.clear();
}

namespace {

// What cell i's shared edge with a higher-index neighbour j takes from j (its contour
// integrals are the negatives of each other for the two cells).
struct Transfer {
  int j = 0;
  double mass = 0.0, mx = 0.0, my = 0.0;
};

// Cells [begin, end): their own sums (border edges and the shared edges they walk), the
// transfers to higher-index cells and the couplings, both in walk order.
void evaluate_range(const CellIntegrator& integrator, const std::vector<Point>& sites,
                    const std::vector<double>& weights, bool couplings, int begin, int end,
                    CellEvaluation& out, std::vector<Transfer>& transfers,
                    std::vector<CellCoupling>& coupled) {
  const double width = integrator.width(), height = integrator.height();
  std::vector<Point> polygon;
  std::vector<int> labels;
  ClipScratch scratch;
  for (int i = begin; i < end; ++i) {
    clip_cell(i, sites, weights, out.adjacency, width, height, polygon, labels, scratch);
    CellSums& sums = out.cells[i];
    const std::size_t m = polygon.size();
    for (std::size_t v = 0; v < m; ++v) {
      const Point a = polygon[v], b = polygon[v + 1 == m ? 0 : v + 1];
      sums.area += 0.5 * (a.x * b.y - b.x * a.y);
      const int j = labels[v];
      if (j < 0) {
        integrator.add_edge(a, b, sums, nullptr);
        continue;
      }
      // A shared edge is walked once, by the lower index (this also makes the total exact).
      if (j < i) continue;
      CellSums edge;
      LineSums line;
      integrator.add_edge(a, b, edge, couplings ? &line : nullptr);
      sums.mass += edge.mass;
      sums.mx += edge.mx;
      sums.my += edge.my;
      transfers.push_back({j, edge.mass, edge.mx, edge.my});
      if (!couplings) continue;
      const double dx = sites[i].x - sites[j].x, dy = sites[i].y - sites[j].y;
      const double dist = std::sqrt(dx * dx + dy * dy);
      if (line.mass > 0.0 && dist > 0.0) {
        coupled.push_back({i, j, line.mass / (2.0 * dist), line.mass, {line.mx, line.my}, dist});
      }
    }
  }
}

}  // namespace

void evaluate_cells(const CellIntegrator& integrator, const std::vector<Point>& sites,
                    const std::vector<double>& weights, bool couplings, CellEvaluation& out) {
  out.adjacency = power_neighbors(sites, weights, integrator.width(), integrator.height(),
                                  integrator.threads());
  out.cells.assign(sites.size(), CellSums{});
  out.couplings.clear();
  // Every cell's own sums are independent of the others; the transfers and couplings are
  // then applied in index order, so the result is the same for any thread count.
  const int chunks = thread_count(integrator.threads(), sites.size() / 1024 + 1);
  std::vector<std::vector<Transfer>> transfers(static_cast<std::size_t>(chunks));
  std::vector<std::vector<CellCoupling>> coupled(static_cast<std::size_t>(chunks));
  parallel_chunks(sites.size(), chunks, [&](int c, std::size_t begin, std::size_t end) {
    transfers[c].reserve(3 * (end - begin));
    if (couplings) coupled[c].reserve(3 * (end - begin));
    evaluate_range(integrator, sites, weights, couplings, static_cast<int>(begin),
                   static_cast<int>(end), out, transfers[c], coupled[c]);
  });
  for (int c = 0; c < chunks; ++c) {
    for (const Transfer& t : transfers[c]) {
      CellSums& other = out.cells[t.j];
      other.mass -= t.mass;
      other.mx -= t.mx;
      other.my -= t.my;
    }
    out.couplings.insert(out.couplings.end(), coupled[c].begin(), coupled[c].end());
  }
}

}  // namespace scribble::detail
