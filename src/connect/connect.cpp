// The connect stage: stipples to line drawings. Graph styles (MST, Delaunay) come from the
// Delaunay triangulation (the Euclidean MST is a subgraph of it, so Kruskal over its edges
// gives the MST in O(n log n)); the dual styles (Voronoi, cubes, and the centroid variants of
// Ahmed 2015, Fig. 3 and 5) join per-triangle centres. See docs/pipeline.md.
#include "scribble/connect.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/delaunay.hpp"
#include "geometry/segments.hpp"
#include "geometry/union_find.hpp"
#include "scribble/error.hpp"

namespace scribble {
namespace {

using detail::Segment;
using detail::Triangulation;

std::vector<Segment> mst_segments(const std::vector<Point>& pts, const Triangulation& tri) {
  std::vector<std::pair<int, int>> edges = tri.edges;
  std::vector<double> len(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    len[e] = distance(pts[edges[e].first], pts[edges[e].second]);
  }
  std::vector<std::size_t> order(edges.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Ties broken by edge index, so the tree is deterministic.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return len[a] < len[b]; });
  detail::UnionFind sets(pts.size());
  std::vector<Segment> out;
  for (std::size_t e : order) {
    if (!sets.unite(edges[e].first, edges[e].second)) continue;
    out.push_back({pts[edges[e].first], pts[edges[e].second]});
  }
  return out;
}

std::vector<Segment> delaunay_segments(const std::vector<Point>& pts, const Triangulation& tri) {
  std::vector<Segment> out;
  out.reserve(tri.edges.size());
  for (auto [a, b] : tri.edges) out.push_back({pts[a], pts[b]});
  return out;
}

Point centroid(const Point& a, const Point& b, const Point& c) {
  return {(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0};
}

std::vector<Point> triangle_centres(const std::vector<Point>& pts, const Triangulation& tri,
                                    bool circumcentres) {
  std::vector<Point> c(tri.triangles.size());
  for (std::size_t t = 0; t < c.size(); ++t) {
    const auto& v = tri.triangles[t];
    c[t] = circumcentres ? detail::circumcenter(pts[v[0]], pts[v[1]], pts[v[2]])
                         : centroid(pts[v[0]], pts[v[1]], pts[v[2]]);
  }
  return c;
}

// Dual edges: centres of adjacent triangles joined; on the hull, a ray from the centre along
// the outward normal of the hull edge, long enough to leave the frame. Then the frame itself,
// which closes the unbounded cells.
std::vector<Segment> dual_segments(const std::vector<Point>& pts, const Triangulation& tri,
                                   const std::vector<Point>& centre, const Rect& frame) {
  std::vector<Segment> out;
  const double reach = 4.0 * (frame.width() + frame.height());
  for (std::size_t t = 0; t < tri.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int u = tri.neighbors[t][k];
      if (u >= 0) {
        if (static_cast<std::size_t>(u) > t) out.push_back({centre[t], centre[u]});
        continue;
      }
      // Hull edge opposite vertex k: from a to b, with the triangle on its left (CCW in a
      // y-up frame), so the outward normal is (dy, -dx) normalised.
      const Point& a = pts[tri.triangles[t][(k + 1) % 3]];
      const Point& b = pts[tri.triangles[t][(k + 2) % 3]];
      const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
      if (len == 0.0) continue;
      const Point far{centre[t].x + dy / len * reach, centre[t].y - dx / len * reach};
      out.push_back({centre[t], far});
    }
  }
  std::vector<Segment> clipped;
  clipped.reserve(out.size() + 4);
  for (Segment s : out) {
    if (detail::clip_segment(s, frame)) clipped.push_back(s);
  }
  const Point c00{frame.x0, frame.y0}, c10{frame.x1, frame.y0}, c11{frame.x1, frame.y1},
      c01{frame.x0, frame.y1};
  // The frame is split where clipped edges end on it, so chaining sees the joints.
  std::vector<Point> on_frame{c00, c10, c11, c01};
  for (const Segment& s : clipped) {
    for (const Point& p : {s.a, s.b}) {
      const double eps = 1e-9 * (frame.width() + frame.height());
      if (std::abs(p.x - frame.x0) < eps || std::abs(p.x - frame.x1) < eps ||
          std::abs(p.y - frame.y0) < eps || std::abs(p.y - frame.y1) < eps) {
        on_frame.push_back(p);
      }
    }
  }
  // Order frame points by perimeter position and join consecutive ones.
  auto perimeter = [&](const Point& p) {
    const double w = frame.width(), h = frame.height();
    const double eps = 1e-9 * (w + h);
    if (std::abs(p.y - frame.y0) < eps) return p.x - frame.x0;
    if (std::abs(p.x - frame.x1) < eps) return w + (p.y - frame.y0);
    if (std::abs(p.y - frame.y1) < eps) return w + h + (frame.x1 - p.x);
    return 2 * w + h + (frame.y1 - p.y);
  };
  std::sort(on_frame.begin(), on_frame.end(),
            [&](const Point& a, const Point& b) { return perimeter(a) < perimeter(b); });
  for (std::size_t i = 0; i < on_frame.size(); ++i) {
    clipped.push_back({on_frame[i], on_frame[(i + 1) % on_frame.size()]});
  }
  return clipped;
}

// Each triangle's centre joined to its three vertices, clipped to the frame.
std::vector<Segment> spoke_segments(const std::vector<Point>& pts, const Triangulation& tri,
                                    const std::vector<Point>& centre, const Rect& frame) {
  std::vector<Segment> out;
  out.reserve(3 * tri.triangles.size());
  for (std::size_t t = 0; t < tri.triangles.size(); ++t) {
    for (int v : tri.triangles[t]) {
      Segment s{centre[t], pts[v]};
      if (detail::clip_segment(s, frame)) out.push_back(s);
    }
  }
  return out;
}

}  // namespace

void ConnectOptions::validate() const { tour.validate(); }

Drawing connect(const std::vector<Point>& points, double width, double height,
                const ConnectOptions& options) {
  options.validate();
  if (!(width > 0) || !(height > 0) || !std::isfinite(width) || !std::isfinite(height)) {
    throw Error("frame", "width and height must be positive");
  }
  for (const Point& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw Error("points", "non-finite coordinate");
  }
  Drawing d;
  d.width = width;
  d.height = height;
  const Rect frame{0.0, 0.0, width, height};
  const Style style = options.style;
  if (style_info(style).family == StyleFamily::kDensityDivision) {
    throw OptionError("style", std::string(style_name(style)) +
                                   " divides the image itself and cannot connect given points "
                                   "(use scribble render)");
  }
  if (style == Style::kStipples) {
    d.dots = points;
    return d;
  }
  if (style == Style::kTsp) {
    if (points.size() >= 2) {
      const std::vector<int> order = solve_tour(points, options.tour);
      Polyline tour;
      tour.points.reserve(order.size());
      for (int i : order) tour.points.push_back(points[i]);
      tour.closed = tour.points.size() > 2;
      d.lines.push_back(std::move(tour));
    }
    return d;
  }
  report_progress(options.progress, "connect", 0.0);
  const Triangulation tri = detail::triangulate(points);
  report_progress(options.progress, "connect", 0.5);
  std::vector<Segment> segments;
  switch (style) {
    case Style::kMst:
      segments = mst_segments(points, tri);
      break;
    case Style::kDelaunay:
      segments = delaunay_segments(points, tri);
      break;
    case Style::kVoronoi:
    case Style::kOrganic:
      segments = dual_segments(points, tri, triangle_centres(points, tri, style == Style::kVoronoi),
                               frame);
      break;
    case Style::kCubes:
    case Style::kCubesEven:
      segments =
          spoke_segments(points, tri, triangle_centres(points, tri, style == Style::kCubes), frame);
      break;
    default:
      break;
  }
  if (style == Style::kVoronoi || style == Style::kOrganic) {
    if (tri.triangles.empty()) segments.clear();  // no cells without triangles
  }
  d.lines = detail::chain_segments(segments);
  report_progress(options.progress, "connect", 1.0);
  return d;
}

}  // namespace scribble
