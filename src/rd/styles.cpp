// The four RD connection styles (our reading of Ahmed, NPAR 2014; see docs/rd.md).
//  - edges: every cut and the frame.
//  - tree:  for each cut, the two facing leaves (one on each side) with the longest shared
//           boundary are linked through the middle of that boundary (the "door"): one link
//           per internal node, so n - 1 links joining the two connected halves: a spanning tree.
//  - maze:  the edges with a gap at each door: passages exist exactly along tree links, so
//           there is one path between any two cells (a perfect maze).
//  - loop:  the contour of the tree. Each door gets two ports on the shared boundary; inside
//           each leaf, cyclically consecutive ports of different links are joined through an
//           inner rectangle (or ellipse, for the round variant) half the leaf's size. Pieces
//           stay inside their leaf and never cross (consecutive pairings on a convex
//           boundary), so the result is one simple closed curve around the tree.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "geometry/segments.hpp"
#include "scribble/error.hpp"
#include "scribble/rd.hpp"

namespace scribble {
namespace {

using detail::Segment;

// Leaves of subtree `node` whose rectangle has a side on the cut line of `parent`.
void facing_leaves(const Division& d, int node, bool vertical, double cut, bool far_side,
                   std::vector<int>& out) {
  const DivisionNode& n = d.nodes[node];
  for (int i = n.first_leaf; i < n.first_leaf + n.count; ++i) {
    const Rect& r = d.nodes[d.leaves[i]].rect;
    const double side = vertical ? (far_side ? r.x1 : r.x0) : (far_side ? r.y1 : r.y0);
    if (side == cut) out.push_back(i);
  }
}

}  // namespace

std::vector<RdLink> rd_links(const Division& d) {
  std::vector<RdLink> links;
  links.reserve(d.leaves.size());
  std::vector<int> left, right;
  for (const DivisionNode& n : d.nodes) {
    if (n.child[0] < 0) continue;
    left.clear();
    right.clear();
    facing_leaves(d, n.child[0], n.vertical_cut, n.cut, true, left);
    facing_leaves(d, n.child[1], n.vertical_cut, n.cut, false, right);
    RdLink best;
    double best_overlap = -1.0, lo_best = 0.0, hi_best = 0.0;
    for (int a : left) {
      const Rect& ra = d.nodes[d.leaves[a]].rect;
      for (int b : right) {
        const Rect& rb = d.nodes[d.leaves[b]].rect;
        const double lo = n.vertical_cut ? std::max(ra.y0, rb.y0) : std::max(ra.x0, rb.x0);
        const double hi = n.vertical_cut ? std::min(ra.y1, rb.y1) : std::min(ra.x1, rb.x1);
        if (hi - lo > best_overlap) {
          best_overlap = hi - lo, lo_best = lo, hi_best = hi;
          best.a = a, best.b = b;
        }
      }
    }
    const double mid = 0.5 * (lo_best + hi_best);
    best.door = n.vertical_cut ? Point{n.cut, mid} : Point{mid, n.cut};
    best.vertical = n.vertical_cut;
    best.door_width = best_overlap;
    links.push_back(best);
  }
  return links;
}

namespace {

std::vector<Segment> frame_segments(const Rect& f) {
  const Point a{f.x0, f.y0}, b{f.x1, f.y0}, c{f.x1, f.y1}, e{f.x0, f.y1};
  return {{a, b}, {b, c}, {c, e}, {e, a}};
}

Segment cut_segment(const DivisionNode& n) {
  const Rect& r = n.rect;
  return n.vertical_cut ? Segment{{n.cut, r.y0}, {n.cut, r.y1}}
                        : Segment{{r.x0, n.cut}, {r.x1, n.cut}};
}

// Position along a rectangle's boundary, clockwise on screen from the top-left corner.
double perimeter_param(const Rect& r, const Point& p) {
  const double w = r.width(), h = r.height();
  const double dt = std::abs(p.y - r.y0), dr = std::abs(p.x - r.x1), db = std::abs(p.y - r.y1);
  const double dl = std::abs(p.x - r.x0), m = std::min({dt, dr, db, dl});
  if (m == dt) return std::clamp(p.x - r.x0, 0.0, w);
  if (m == dr) return w + std::clamp(p.y - r.y0, 0.0, h);
  if (m == db) return w + h + std::clamp(r.x1 - p.x, 0.0, w);
  return 2 * w + h + std::clamp(r.y1 - p.y, 0.0, h);
}

// A point on the inner shape of a leaf (centre c, half sizes hw, hh) at boundary angle of p.
Point inner_point(const Point& c, double hw, double hh, const Point& p, bool round) {
  const double dx = p.x - c.x, dy = p.y - c.y;
  if (round) {
    const double a = std::atan2(dy / hh, dx / hw);
    return {c.x + hw * std::cos(a), c.y + hh * std::sin(a)};
  }
  return {c.x + 0.5 * dx, c.y + 0.5 * dy};  // homothety: boundary to inner boundary
}

// The inner path of a leaf from the inner point of port u to that of port v, walking
// clockwise (on screen) around the inner rectangle or ellipse.
void inner_walk(const Rect& r, const Point& u, const Point& v, bool round, bool whole,
                std::vector<Point>& out) {
  const Point c{0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1)};
  const double hw = 0.25 * r.width(), hh = 0.25 * r.height();
  const Rect inner{c.x - hw, c.y - hh, c.x + hw, c.y + hh};
  const Point iu = inner_point(c, 2 * hw, 2 * hh, u, false);
  const Point iv = inner_point(c, 2 * hw, 2 * hh, v, false);
  const double per = 2.0 * (inner.width() + inner.height());
  const double su = perimeter_param(inner, iu);
  double sv = perimeter_param(inner, iv);
  if (sv <= su || whole) sv += per;
  if (round) {
    // Sample the ellipse between the two angles, clockwise on screen = increasing atan2 with
    // y down.
    const double au = std::atan2((iu.y - c.y) / hh, (iu.x - c.x) / hw);
    double av = std::atan2((iv.y - c.y) / hh, (iv.x - c.x) / hw);
    while (av <= au) av += 2.0 * std::numbers::pi;
    if (whole) av = au + 2.0 * std::numbers::pi;
    const int steps = std::max(2, static_cast<int>(std::ceil((av - au) / (std::numbers::pi / 12))));
    for (int k = 0; k <= steps; ++k) {
      const double a = au + (av - au) * k / steps;
      out.push_back({c.x + hw * std::cos(a), c.y + hh * std::sin(a)});
    }
    return;
  }
  out.push_back(iu);
  // Corners of the inner rectangle at parameters w, w+h, 2w+h, 2w+2h (and again + per).
  const double w = inner.width(), h = inner.height();
  const double corner_s[4] = {w, w + h, 2 * w + h, 2 * w + 2 * h};
  const Point corner[4] = {
      {inner.x1, inner.y0}, {inner.x1, inner.y1}, {inner.x0, inner.y1}, {inner.x0, inner.y0}};
  for (int lap = 0; lap < 3; ++lap) {
    for (int k = 0; k < 4; ++k) {
      const double s = corner_s[k] + lap * per;
      if (s > su && s < sv) out.push_back(corner[k]);
    }
  }
  out.push_back(iv);
}

Polyline loop_drawing(const Division& d, const std::vector<RdLink>& links, bool round) {
  Polyline loop;
  loop.closed = true;
  const std::size_t nl = d.leaves.size();
  if (nl == 1) {
    const Rect& r = d.nodes[d.leaves[0]].rect;
    const Point top{0.5 * (r.x0 + r.x1), r.y0};
    inner_walk(r, top, top, round, true, loop.points);
    loop.points.pop_back();
    return loop;
  }
  // Ports: two per link, on the shared boundary either side of the door.
  std::vector<Point> port(2 * links.size());
  std::vector<int> port_link(port.size());
  std::vector<std::vector<int>> leaf_ports(nl);
  for (std::size_t i = 0; i < links.size(); ++i) {
    const RdLink& l = links[i];
    const double delta = 0.25 * l.door_width;
    const Point step = l.vertical ? Point{0.0, delta} : Point{delta, 0.0};
    port[2 * i] = {l.door.x - step.x, l.door.y - step.y};
    port[2 * i + 1] = {l.door.x + step.x, l.door.y + step.y};
    for (std::size_t k = 2 * i; k <= 2 * i + 1; ++k) {
      port_link[k] = static_cast<int>(i);
      leaf_ports[static_cast<std::size_t>(l.a)].push_back(static_cast<int>(k));
      leaf_ports[static_cast<std::size_t>(l.b)].push_back(static_cast<int>(k));
    }
  }
  // Pieces: inside each leaf, sorted clockwise from the top-left corner, ports come in pairs
  // (the two ports of one link are adjacent and never straddle the corner). Each pair's
  // second port is joined to the next pair's first port.
  struct Piece {
    int from, to;
    std::vector<Point> path;
  };
  std::vector<Piece> pieces;
  pieces.reserve(port.size());
  std::vector<std::array<int, 2>> port_pieces(port.size(), {-1, -1});
  auto attach = [&](int p, int piece) { port_pieces[p][port_pieces[p][0] < 0 ? 0 : 1] = piece; };
  for (std::size_t leaf = 0; leaf < nl; ++leaf) {
    const Rect& r = d.nodes[d.leaves[leaf]].rect;
    auto& lp = leaf_ports[leaf];
    std::sort(lp.begin(), lp.end(), [&](int x, int y) {
      return perimeter_param(r, port[x]) < perimeter_param(r, port[y]);
    });
    const std::size_t m = lp.size();
    for (std::size_t k = 0; k + 1 < m; k += 2) {
      const int from = lp[k + 1], to = lp[(k + 2) % m];
      Piece piece{from, to, {port[from]}};
      inner_walk(r, port[from], port[to], round, false, piece.path);
      piece.path.push_back(port[to]);
      attach(from, static_cast<int>(pieces.size()));
      attach(to, static_cast<int>(pieces.size()));
      pieces.push_back(std::move(piece));
    }
  }
  // Walk the pieces: leave each one at its far port and continue with that port's other piece.
  std::vector<char> used(pieces.size(), 0);
  int current = 0, at = pieces[0].from;
  for (std::size_t steps = 0; steps < pieces.size() && !used[current]; ++steps) {
    used[current] = 1;
    const Piece& piece = pieces[current];
    if (piece.from == at) {
      loop.points.insert(loop.points.end(), piece.path.begin(), piece.path.end() - 1);
      at = piece.to;
    } else {
      loop.points.insert(loop.points.end(), piece.path.rbegin(), piece.path.rend() - 1);
      at = piece.from;
    }
    const auto& pp = port_pieces[at];
    current = pp[0] == current ? pp[1] : pp[0];
    if (current < 0) break;
  }
  return loop;
}

}  // namespace

Drawing rd_drawing(const Division& d, Style style) {
  if (style_info(style).family != StyleFamily::kDensityDivision) {
    throw OptionError("style",
                      std::string(style_name(style)) + " is not a recursive-division style");
  }
  Drawing out;
  const Rect frame = d.nodes[0].rect;
  out.width = frame.x1;
  out.height = frame.y1;
  std::vector<Segment> segs;
  switch (style) {
    case Style::kRdEdges: {
      segs = frame_segments(frame);
      for (const DivisionNode& n : d.nodes) {
        if (n.child[0] >= 0) segs.push_back(cut_segment(n));
      }
      out.lines = detail::chain_segments(segs);
      break;
    }
    case Style::kRdTree: {
      for (const RdLink& l : rd_links(d)) {
        Polyline p;
        p.points = {d.leaf_point(l.a), l.door, d.leaf_point(l.b)};
        out.lines.push_back(std::move(p));
      }
      break;
    }
    case Style::kRdMaze: {
      segs = frame_segments(frame);
      const std::vector<RdLink> links = rd_links(d);
      std::size_t li = 0;
      for (const DivisionNode& n : d.nodes) {
        if (n.child[0] < 0) continue;
        const RdLink& l = links[li++];  // rd_links has one link per internal node, in order
        const Segment s = cut_segment(n);
        const double g = 0.5 * l.door_width;
        if (n.vertical_cut) {
          segs.push_back({s.a, {s.a.x, l.door.y - 0.5 * g}});
          segs.push_back({{s.a.x, l.door.y + 0.5 * g}, s.b});
        } else {
          segs.push_back({s.a, {l.door.x - 0.5 * g, s.a.y}});
          segs.push_back({{l.door.x + 0.5 * g, s.a.y}, s.b});
        }
      }
      out.lines = detail::chain_segments(segs);
      break;
    }
    case Style::kRdLoop:
    case Style::kRdLoopRound:
      out.lines.push_back(loop_drawing(d, rd_links(d), style == Style::kRdLoopRound));
      break;
    default:
      break;
  }
  return out;
}

}  // namespace scribble
