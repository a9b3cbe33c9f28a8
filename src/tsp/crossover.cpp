// Partition crossover. The edges in exactly one of the two tours fall into connected
// components; every city outside them has the same two neighbours in both tours. Taking one
// component's edges from b (and the rest from a) keeps every degree at 2, so the only question
// is whether the result is one cycle; that is checked on the graph of the differing cities
// alone, where each common path between two of them counts as one edge (O(m) per check for m
// differing cities).
#include "tsp/crossover.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "geometry/union_find.hpp"

namespace scribble::detail {

namespace {

// The cycle checks' budget, in steps over the differing cities per city of the tour.
constexpr std::int64_t kChecksPerCity = 256;

// Both neighbours of every city in a tour: [2c] previous, [2c + 1] next.
std::vector<int> neighbours(const std::vector<int>& order) {
  const int n = static_cast<int>(order.size());
  std::vector<int> nb(2 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    nb[2 * order[i]] = order[(i + n - 1) % n];
    nb[2 * order[i] + 1] = order[(i + 1) % n];
  }
  return nb;
}

bool has_edge(const std::vector<int>& nb, int u, int w) {
  return nb[2 * u] == w || nb[2 * u + 1] == w;
}

// Items grouped by a key in [0, keys) (counting sort, items in their given order within a
// key): key k's items are items[first[k]] .. items[first[k + 1] - 1].
struct Buckets {
  std::vector<int> first, items;
  int size(int k) const { return first[k + 1] - first[k]; }
};

// `key(item)` < 0 leaves an item out.
template <typename Key>
Buckets bucket(int keys, const std::vector<int>& items, Key key) {
  Buckets b;
  b.first.assign(static_cast<std::size_t>(keys) + 1, 0);
  for (int v : items) {
    if (key(v) >= 0) ++b.first[key(v) + 1];
  }
  std::partial_sum(b.first.begin(), b.first.end(), b.first.begin());
  b.items.resize(static_cast<std::size_t>(b.first[keys]));
  std::vector<int> fill(b.first.begin(), b.first.end() - 1);
  for (int v : items) {
    if (key(v) >= 0) b.items[fill[key(v)]++] = v;
  }
  return b;
}

}  // namespace

Crossover partition_crossover(const std::vector<int>& a, const std::vector<int>& b,
                              const Metric& d) {
  const int n = static_cast<int>(a.size());
  Crossover out;
  out.order = a;
  const std::vector<int> na = neighbours(a), nb = neighbours(b);

  // The differing cities and the components of the differing edges.
  std::vector<char> differs(static_cast<std::size_t>(n), 0);
  UnionFind uf(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    for (int s = 0; s < 2; ++s) {
      if (!has_edge(nb, v, na[2 * v + s])) differs[v] = 1, uf.unite(v, na[2 * v + s]);
      if (!has_edge(na, v, nb[2 * v + s])) uf.unite(v, nb[2 * v + s]);
    }
  }
  std::vector<int> comp(static_cast<std::size_t>(n), -1);
  std::vector<int> root_comp(static_cast<std::size_t>(n), -1);
  int comps = 0;
  std::vector<int> cities;  // the differing ones
  for (int v = 0; v < n; ++v) {
    if (!differs[v]) continue;
    const int r = uf.find(v);
    if (root_comp[r] < 0) root_comp[r] = comps++;
    comp[v] = root_comp[r];
    cities.push_back(v);
  }
  if (comps == 0) return out;
  const int m = static_cast<int>(cities.size());

  // The component's length in each tour (its edges counted once, from their first end).
  std::vector<double> gain(static_cast<std::size_t>(comps), 0.0);  // length in a - in b
  for (int v : cities) {
    const int an = na[2 * v + 1], bn = nb[2 * v + 1];
    if (!has_edge(nb, v, an)) gain[comp[v]] += d(v, an);
    if (!has_edge(na, v, bn)) gain[comp[v]] -= d(v, bn);
  }

  // The reduced graph: per differing city, its partner along a common path (or -1), and its
  // differing neighbours in a and in b.
  std::vector<int> link(static_cast<std::size_t>(n), -1);
  std::vector<int> link_length(static_cast<std::size_t>(n), 0);  // in edges
  for (int v : cities) {
    for (int s = 0; s < 2; ++s) {
      int prev = v, cur = na[2 * v + s], length = 1;
      if (!has_edge(nb, v, cur)) continue;
      while (!differs[cur]) {
        const int next = na[2 * cur] == prev ? na[2 * cur + 1] : na[2 * cur];
        prev = cur, cur = next, ++length;
      }
      link[v] = cur;
      link_length[v] = length;
    }
  }
  std::vector<char> take_b(static_cast<std::size_t>(comps), 0);
  // The two neighbours of v in the reduced graph of the current choice.
  const auto reduced = [&](int v, int out2[2]) {
    const std::vector<int>& t = take_b[comp[v]] ? nb : na;
    const std::vector<int>& other = take_b[comp[v]] ? na : nb;
    int k = 0;
    if (link[v] >= 0) out2[k++] = link[v];
    for (int s = 0; s < 2 && k < 2; ++s) {
      if (!has_edge(other, v, t[2 * v + s])) out2[k++] = t[2 * v + s];
    }
    return k == 2;
  };
  // Each check walks the m differing cities; the checks stop (leaving the rest of a as it is)
  // after kChecksPerCity * n such steps, so a crossover stays O(n) however many components
  // fail.
  const std::int64_t max_steps = kChecksPerCity * static_cast<std::int64_t>(n);
  std::int64_t steps = 0;
  const auto one_cycle = [&]() {
    steps += m;
    const int start = cities[0];
    int prev = -1, cur = start, count = 0;
    do {
      int nbr[2];
      if (!reduced(cur, nbr)) return false;
      const int next = nbr[0] != prev ? nbr[0] : nbr[1];
      prev = cur, cur = next;
      ++count;
    } while (cur != start && count <= m);
    return count == m;
  };

  const Buckets members = bucket(comps, cities, [&](int v) { return comp[v]; });
  std::vector<int> components(static_cast<std::size_t>(comps));
  std::iota(components.begin(), components.end(), 0);

  std::vector<int> by_gain(static_cast<std::size_t>(comps));
  std::iota(by_gain.begin(), by_gain.end(), 0);
  std::stable_sort(by_gain.begin(), by_gain.end(), [&](int x, int y) { return gain[x] > gain[y]; });
  // Single components first, shortest in b by most.
  std::vector<int> blocked;
  for (int c : by_gain) {
    if (!(gain[c] > 0.0) || steps > max_steps) break;
    take_b[c] = 1;
    if (!one_cycle()) take_b[c] = 0, blocked.push_back(c);
  }
  // Then groups of the components not taken, joined by common paths of at most `reach`
  // edges, for growing reach: the parts of one change go together (a double bridge's
  // differences, for one, are two components that only go together), and near ones first.
  for (int reach = 4; !blocked.empty() && steps <= max_steps; reach *= 4) {
    UnionFind groups(static_cast<std::size_t>(comps));
    for (int v : cities) {
      if (link[v] >= 0 && link_length[v] <= reach && !take_b[comp[v]] && !take_b[comp[link[v]]]) {
        groups.unite(comp[v], comp[link[v]]);
      }
    }
    std::vector<double> group_gain(static_cast<std::size_t>(comps), 0.0);
    for (int c = 0; c < comps; ++c) {
      if (!take_b[c]) group_gain[groups.find(c)] += gain[c];
    }
    // The members of each group: its untaken components, by their root.
    const Buckets group =
        bucket(comps, components, [&](int c) { return take_b[c] ? -1 : groups.find(c); });
    const auto set_group = [&](int g, char value) {
      for (int i = group.first[g]; i < group.first[g + 1]; ++i) take_b[group.items[i]] = value;
    };
    std::vector<char> tried(static_cast<std::size_t>(comps), 0);
    std::vector<int> still;
    for (int c : blocked) {
      const int g = groups.find(c);
      const bool alone = group.size(g) < 2;
      if (take_b[c] || alone || tried[g] || !(group_gain[g] > 0.0) || steps > max_steps) {
        if (!take_b[c]) still.push_back(c);
        continue;
      }
      set_group(g, 1);
      if (!one_cycle()) {
        set_group(g, 0);
        still.push_back(c);
      }
      tried[g] = 1;
    }
    blocked.swap(still);
    if (reach >= n) break;
  }

  // The offspring: every city takes the neighbours of its tour of choice.
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(n));
  int prev = -1, cur = a[0];
  for (int i = 0; i < n; ++i) {
    order.push_back(cur);
    const std::vector<int>& t = comp[cur] >= 0 && take_b[comp[cur]] ? nb : na;
    const int next = t[2 * cur] != prev ? t[2 * cur] : t[2 * cur + 1];
    prev = cur, cur = next;
  }
  if (cur != a[0]) return out;  // not one cycle: cannot happen once one_cycle() held
  out.order = std::move(order);
  for (int c = 0; c < comps; ++c) {
    if (!take_b[c]) continue;
    out.gain += gain[c];
    out.switched.insert(out.switched.end(), members.items.begin() + members.first[c],
                        members.items.begin() + members.first[c + 1]);
  }
  return out;
}

}  // namespace scribble::detail
