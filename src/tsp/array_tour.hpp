// Tour as an array of cities plus each city's position, with an orientation bit. Reversing a
// path costs min(len, n - len) swaps: the shorter side is reversed and, when that is the
// complement, the orientation bit is flipped, which leaves the same oriented cycle.
#pragma once

#include <algorithm>
#include <vector>

namespace scribble::detail {

class ArrayTour {
 public:
  explicit ArrayTour(const std::vector<int>& order)
      : order_(order), pos_(order.size()), n_(static_cast<int>(order.size())) {
    for (int i = 0; i < n_; ++i) pos_[order_[i]] = i;
  }

  int size() const { return n_; }
  int next(int c) const {
    int p = pos_[c] + (reversed_ ? -1 : 1);
    if (p == n_) p = 0;
    if (p < 0) p = n_ - 1;
    return order_[p];
  }
  int prev(int c) const {
    int p = pos_[c] + (reversed_ ? 1 : -1);
    if (p == n_) p = 0;
    if (p < 0) p = n_ - 1;
    return order_[p];
  }
  // Position of `c` when walking the tour forwards from at(0).
  int index(int c) const { return reversed_ ? n_ - 1 - pos_[c] : pos_[c]; }
  int at(int i) const { return reversed_ ? order_[n_ - 1 - i] : order_[i]; }
  // True when b lies on the forward path from a to c (inclusive).
  bool between(int a, int b, int c) const {
    const int ia = index(a);
    int ib = index(b) - ia;
    int ic = index(c) - ia;
    if (ib < 0) ib += n_;
    if (ic < 0) ic += n_;
    return ib <= ic;
  }
  // Swaps reverse(a, b) would make: min(path length, n - path length) / 2.
  int reverse_cost(int a, int b) const {
    int len = index(b) - index(a);
    if (len < 0) len += n_;
    len += 1;
    return std::min(len, n_ - len) / 2;
  }
  // Reverses the forward path a -> ... -> b, so prev(a) is followed by b and a by next(b).
  // Afterwards the path b -> ... -> a is the reversed one: reverse(b, a) undoes it.
  void reverse(int a, int b) {
    int i = pos_[a];
    int j = pos_[b];
    if (reversed_) std::swap(i, j);
    int len = j - i;
    if (len < 0) len += n_;
    len += 1;
    if (2 * len > n_) {
      const int ni = j + 1 == n_ ? 0 : j + 1;
      const int nj = i == 0 ? n_ - 1 : i - 1;
      i = ni;
      j = nj;
      len = n_ - len;
      reversed_ = !reversed_;
    }
    // Swap pairs inward, in runs that do not wrap around the array ends.
    for (int left = len / 2; left > 0;) {
      const int run = std::min({left, n_ - i, j + 1});
      int* const order = order_.data();
      int* const pos = pos_.data();
      for (int s = 0; s < run; ++s, ++i, --j) {
        const int ci = order[i];
        const int cj = order[j];
        order[i] = cj;
        pos[cj] = i;
        order[j] = ci;
        pos[ci] = j;
      }
      left -= run;
      if (i == n_) i = 0;
      if (j < 0) j = n_ - 1;
    }
  }
  // The cities in forward order starting from at(0).
  std::vector<int> order() const {
    std::vector<int> out(order_.size());
    for (int i = 0; i < n_; ++i) out[i] = at(i);
    return out;
  }

 private:
  std::vector<int> order_;
  std::vector<int> pos_;
  int n_;
  bool reversed_ = false;
};

}  // namespace scribble::detail
