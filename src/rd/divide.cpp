// Recursive division into equal-ink rectangles (Ahmed, NPAR 2014, as read in
// docs/rd.md): cut perpendicular to the longer side so the parts hold floor(n/2) : ceil(n/2)
// of the ink. The ink of each node is propagated exactly (total * count / n), and the cut
// position solves mass(first part) = target by bisection on the summed-area table, whose
// rectangle integrals are exact for the pixel-constant density.
#include <cmath>

#include "scribble/error.hpp"
#include "scribble/limits.hpp"
#include "scribble/rd.hpp"

namespace scribble {
namespace {

// Smallest t in [lo, hi] with f(t) >= target, f monotone non-decreasing.
template <typename F>
double solve_cut(F f, double lo, double hi, double target) {
  for (int iter = 0; iter < 200 && hi - lo > 1e-12 * std::max(1.0, std::abs(hi)); ++iter) {
    const double mid = 0.5 * (lo + hi);
    if (f(mid) < target) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

Point Division::leaf_point(int leaf) const {
  const Rect& r = nodes[leaves[leaf]].rect;
  return {0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1)};
}

Division divide(const DensityMap& density, int n) {
  if (n < 1 || static_cast<std::size_t>(n) > limits::kMaxPoints) {
    throw OptionError("count", "rectangle count must be 1.." + std::to_string(limits::kMaxPoints));
  }
  if (!(density.total() > 0.0)) throw Error("image", "has no ink (it is all white)");
  Division div;
  div.nodes.reserve(2 * static_cast<std::size_t>(n));
  div.leaves.reserve(static_cast<std::size_t>(n));
  const double unit = density.total() / n;
  // Explicit stack, children pushed right first so leaves come out in depth-first order.
  struct Task {
    int node;
  };
  DivisionNode root;
  root.rect =
      Rect{0.0, 0.0, static_cast<double>(density.width()), static_cast<double>(density.height())};
  root.count = n;
  div.nodes.push_back(root);
  std::vector<Task> stack{{0}};
  while (!stack.empty()) {
    const int id = stack.back().node;
    stack.pop_back();
    DivisionNode node = div.nodes[id];
    node.first_leaf = static_cast<int>(div.leaves.size());
    if (node.count == 1) {
      div.nodes[id] = node;
      div.leaves.push_back(id);
      continue;
    }
    const Rect r = node.rect;
    const int k = node.count / 2;
    const double target = unit * k;
    node.vertical_cut = r.width() >= r.height();
    Rect first = r, second = r;
    if (node.vertical_cut) {
      node.cut = solve_cut([&](double t) { return density.rect_mass(r.x0, r.y0, t, r.y1); }, r.x0,
                           r.x1, target);
      first.x1 = second.x0 = node.cut;
    } else {
      node.cut = solve_cut([&](double t) { return density.rect_mass(r.x0, r.y0, r.x1, t); }, r.y0,
                           r.y1, target);
      first.y1 = second.y0 = node.cut;
    }
    DivisionNode a, b;
    a.rect = first, a.count = k;
    b.rect = second, b.count = node.count - k;
    node.child[0] = static_cast<int>(div.nodes.size());
    div.nodes.push_back(a);
    node.child[1] = static_cast<int>(div.nodes.size());
    div.nodes.push_back(b);
    div.nodes[id] = node;
    stack.push_back({node.child[1]});
    stack.push_back({node.child[0]});
  }
  return div;
}

}  // namespace scribble
