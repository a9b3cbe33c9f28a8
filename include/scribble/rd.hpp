// Recursive-division (RD) halftoning (Ahmed, NPAR 2014): the image is cut recursively into
// rectangles of equal ink, and the rectangles' topology is drawn in four ways.
#pragma once

#include <vector>

#include "scribble/density.hpp"
#include "scribble/drawing.hpp"
#include "scribble/geometry.hpp"
#include "scribble/progress.hpp"
#include "scribble/style.hpp"

namespace scribble {

// A node of the division tree. Leaves have child[0] == child[1] == -1. An internal node is
// cut perpendicular to its longer side at `cut` (x for a vertical cut, y for a horizontal
// one); child[0] is the left/top part with floor(count/2) leaves, child[1] the rest.
struct DivisionNode {
  Rect rect;
  int count = 1;  // leaves below
  bool vertical_cut = false;
  double cut = 0.0;
  int child[2] = {-1, -1};
  int first_leaf = 0;  // index into Division::leaves of this node's first leaf
};

struct Division {
  std::vector<DivisionNode> nodes;  // nodes[0] is the root (the whole image)
  std::vector<int> leaves;          // node index of each leaf, in tree order
  // Each leaf's point: the centre of its rectangle.
  Point leaf_point(int leaf) const;
};

// Exactly n leaves of ink total/n each (cut positions are solved on the summed-area table to
// 1e-12 of a pixel). REQUIRES n >= 1 and density.total() > 0 (throws Error otherwise).
// O(n log(1/eps)).
Division divide(const DensityMap& density, int n);

// The drawing of a division in one of the density-division styles (geometry only; widths are
// left at defaults): rd-edges, every cut and the frame; rd-tree, a spanning tree, one link
// across each cut between facing leaves; rd-maze, the cuts with one door where the tree
// crosses each, a perfect maze; rd-loop, one closed non-self-intersecting curve around the
// tree; rd-loop-round, the same with rounded corners. Throws OptionError("style", ...) for a style
// of another family.
Drawing rd_drawing(const Division& division, Style style);

// The tree's links as pairs of leaf indices (into division.leaves), one per internal node,
// with the door point on the shared boundary where the link crosses the cut.
struct RdLink {
  int a = 0, b = 0;
  Point door;
  double door_width = 0.0;  // length of the shared boundary of the two leaves
  bool vertical = false;    // the cut (and so the shared boundary) is vertical
};
std::vector<RdLink> rd_links(const Division& division);

}  // namespace scribble
