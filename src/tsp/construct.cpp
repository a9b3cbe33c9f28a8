// Greedy edge matching construction (Bentley 1992, "Fast algorithms for geometric travelling
// salesman problems"; Johnson & McGeoch 1997). Candidate edges come from k-nearest lists, so
// the fragments left over are joined by repeating the matching on their endpoints only.
#include "tsp/construct.hpp"

#include <algorithm>
#include <numeric>

#include "tsp/neighbors.hpp"

namespace scribble::detail {

namespace {

// The matching takes only the nearest few of each candidate row. The rows also hold quadrant
// neighbours, long edges to other clusters; a matching over those would link clusters before
// it had joined their insides (with edges it cannot see, being no one's candidates), and the
// fragments would be poor: on DIMACS-clustered 10^5 cities the greedy tour came out 7 % longer
// (135.2 against 125.9 million), and still 2.4 % after the first local search. Uniform points
// lose nothing (their quadrant neighbours are near). The fragments' ends are joined afterwards
// over their own nearest ends.
constexpr int kMatchedNeighbors = 5;

struct Candidate {
  double length;
  int a, b;
};

class Fragments {
 public:
  explicit Fragments(int n) : parent_(n), adj_(2 * static_cast<std::size_t>(n), -1), deg_(n, 0) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int find(int a) {
    while (parent_[a] != a) {
      parent_[a] = parent_[parent_[a]];
      a = parent_[a];
    }
    return a;
  }
  bool try_link(int a, int b) {
    if (deg_[a] >= 2 || deg_[b] >= 2) return false;
    const int ra = find(a), rb = find(b);
    if (ra == rb) return false;
    parent_[ra] = rb;
    link(a, b);
    --components_;
    return true;
  }
  void link(int a, int b) {
    adj_[2 * static_cast<std::size_t>(a) + deg_[a]++] = b;
    adj_[2 * static_cast<std::size_t>(b) + deg_[b]++] = a;
  }
  int degree(int a) const { return deg_[a]; }
  int neighbor(int a, int s) const { return adj_[2 * static_cast<std::size_t>(a) + s]; }
  void set_components(int c) { components_ = c; }
  int components() const { return components_; }

 private:
  std::vector<int> parent_;
  std::vector<int> adj_;
  std::vector<int> deg_;
  int components_ = 0;
};

void match(std::vector<Candidate>& edges, Fragments& f) {
  std::sort(edges.begin(), edges.end(), [](const Candidate& u, const Candidate& v) {
    if (u.length != v.length) return u.length < v.length;
    if (u.a != v.a) return u.a < v.a;
    return u.b < v.b;
  });
  for (const Candidate& e : edges) f.try_link(e.a, e.b);
}

}  // namespace

std::vector<int> greedy_tour(const std::vector<Point>& points, const Metric& d,
                             const std::vector<int>& nbr, int k) {
  const int n = static_cast<int>(points.size());
  Fragments f(n);
  f.set_components(n);
  std::vector<Candidate> edges;
  const int kept = std::min(kMatchedNeighbors, k);  // of each row, sorted nearest first
  edges.reserve(static_cast<std::size_t>(n) * kept);
  for (int a = 0; a < n; ++a) {
    for (int s = 0; s < kept; ++s) {
      const int b = nbr[static_cast<std::size_t>(a) * k + s];
      if (b < 0) break;
      // Each pair once: from its smaller end, or from the larger when it is not mutual.
      if (a < b) {
        edges.push_back({d(a, b), a, b});
      } else {
        const int* row = nbr.data() + static_cast<std::size_t>(b) * k;
        if (std::find(row, row + kept, a) == row + kept) edges.push_back({d(a, b), b, a});
      }
    }
  }
  match(edges, f);

  // Join fragments: nearest endpoints of other fragments, matched greedily, until one path.
  constexpr int kEnds = 8;
  while (f.components() > 1) {
    std::vector<int> ends;
    std::vector<Point> end_points;
    for (int a = 0; a < n; ++a) {
      if (f.degree(a) < 2) {
        ends.push_back(a);
        end_points.push_back(points[a]);
      }
    }
    const int m = static_cast<int>(ends.size());
    const int ke = std::min(kEnds, m - 1);
    const std::vector<int> en = nearest_neighbors(end_points, ke);
    edges.clear();
    for (int i = 0; i < m; ++i) {
      for (int s = 0; s < ke; ++s) {
        const int j = en[static_cast<std::size_t>(i) * ke + s];
        if (j < 0) break;
        const int a = ends[i], b = ends[j];
        if (a < b && f.find(a) != f.find(b)) edges.push_back({d(a, b), a, b});
        if (a > b && f.find(a) != f.find(b)) edges.push_back({d(a, b), b, a});
      }
    }
    match(edges, f);
  }

  // Close the Hamiltonian path and walk it.
  int first = -1, last = -1;
  for (int a = 0; a < n; ++a) {
    if (f.degree(a) < 2) {
      if (first < 0) {
        first = a;
      } else {
        last = a;
      }
    }
  }
  if (first >= 0 && last >= 0) f.link(first, last);
  std::vector<int> order;
  order.reserve(n);
  int prev = -1, cur = 0;
  for (int i = 0; i < n; ++i) {
    order.push_back(cur);
    const int nx = f.neighbor(cur, 0) == prev ? f.neighbor(cur, 1) : f.neighbor(cur, 0);
    prev = cur;
    cur = nx;
  }
  return order;
}

}  // namespace scribble::detail
