// Disjoint sets over 0..n-1 (path halving), for Kruskal's MST and connected components.
#pragma once

#include <cstddef>
#include <numeric>
#include <vector>

namespace scribble::detail {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int v) {
    while (parent_[v] != v) v = parent_[v] = parent_[parent_[v]];
    return v;
  }
  // Joins the sets of a and b (a's root goes under b's); false when they were one already.
  bool unite(int a, int b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    parent_[a] = b;
    return true;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace scribble::detail
