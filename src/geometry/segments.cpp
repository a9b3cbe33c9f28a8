// Segment graphs and their Euler-trail decomposition (Hierholzer's algorithm on a graph made
// Eulerian by pairing odd vertices with virtual edges; the cut circuit gives exactly the
// lower bound of max(1, odd/2) trails per component).
#include "geometry/segments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "geometry/clip.hpp"
#include "geometry/union_find.hpp"

namespace scribble::detail {

bool clip_segment(Segment& s, const Rect& f) {
  double t0 = 0.0, t1 = 1.0;
  if (!clip_parameters(s.a, s.b, f, t0, t1)) return false;
  const Point a = s.a;
  const double dx = s.b.x - a.x, dy = s.b.y - a.y;
  s.a = {a.x + t0 * dx, a.y + t0 * dy};
  s.b = {a.x + t1 * dx, a.y + t1 * dy};
  return t1 > t0;
}

namespace {

struct Key {
  std::int64_t x, y;
  bool operator==(const Key& o) const { return x == o.x && y == o.y; }
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    return std::hash<std::int64_t>()(k.x * 0x9E3779B97F4A7C15LL ^ k.y);
  }
};
Key snap(const Point& p) {
  return {static_cast<std::int64_t>(std::llround(p.x * 1e7)),
          static_cast<std::int64_t>(std::llround(p.y * 1e7))};
}

// Component id (root) per vertex.
std::vector<int> components(const SegmentGraph& g) {
  UnionFind sets(g.vertices.size());
  for (auto [a, b] : g.edges) sets.unite(a, b);
  std::vector<int> root(g.vertices.size());
  for (std::size_t v = 0; v < root.size(); ++v) root[v] = sets.find(static_cast<int>(v));
  return root;
}

std::vector<int> degrees(const SegmentGraph& g) {
  std::vector<int> deg(g.vertices.size(), 0);
  for (auto [a, b] : g.edges) ++deg[a], ++deg[b];
  return deg;
}

// Interleaves the bits of two 32-bit coordinates (Morton / Z-order).
std::uint64_t morton(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint64_t v) {
    v = (v | (v << 16)) & 0x0000FFFF0000FFFFULL;
    v = (v | (v << 8)) & 0x00FF00FF00FF00FFULL;
    v = (v | (v << 4)) & 0x0F0F0F0F0F0F0F0FULL;
    v = (v | (v << 2)) & 0x3333333333333333ULL;
    return (v | (v << 1)) & 0x5555555555555555ULL;
  };
  return spread(x) | (spread(y) << 1);
}

}  // namespace

SegmentGraph build_graph(const std::vector<Segment>& segments) {
  SegmentGraph g;
  std::unordered_map<Key, int, KeyHash> vertex_of;
  vertex_of.reserve(2 * segments.size());
  auto vertex = [&](const Point& p) {
    auto [it, added] = vertex_of.emplace(snap(p), static_cast<int>(g.vertices.size()));
    if (added) g.vertices.push_back(p);
    return it->second;
  };
  g.edges.reserve(segments.size());
  for (const Segment& s : segments) {
    const int a = vertex(s.a), b = vertex(s.b);
    if (a != b) g.edges.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(g.edges.begin(), g.edges.end());
  g.edges.erase(std::unique(g.edges.begin(), g.edges.end()), g.edges.end());
  return g;
}

std::size_t SegmentGraph::trail_lower_bound() const {
  const std::vector<int> comp = components(*this);
  const std::vector<int> deg = degrees(*this);
  std::unordered_map<int, std::size_t> odd;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    if (deg[v] == 0) continue;
    odd[comp[v]] += deg[v] % 2;
  }
  std::size_t total = 0;
  for (const auto& [c, k] : odd) total += std::max<std::size_t>(1, k / 2);
  return total;
}

std::vector<Segment> segments_of(const std::vector<Polyline>& lines) {
  std::vector<Segment> out;
  for (const Polyline& l : lines) {
    const std::size_t n = l.points.size();
    for (std::size_t i = 0; i + 1 < n; ++i) out.push_back({l.points[i], l.points[i + 1]});
    if (l.closed && n > 2) out.push_back({l.points[n - 1], l.points[0]});
  }
  return out;
}

std::vector<Polyline> euler_trails(const SegmentGraph& g) {
  const int nv = static_cast<int>(g.vertices.size());
  std::vector<std::pair<int, int>> edges = g.edges;
  const std::size_t real_edges = edges.size();
  // Pair the odd vertices of each component along a Morton curve.
  {
    const std::vector<int> comp = components(g);
    const std::vector<int> deg = degrees(g);
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const Point& p : g.vertices) {
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
      y1 = std::max(y1, p.y);
    }
    const double span = std::max({x1 - x0, y1 - y0, 1e-300});
    struct Odd {
      int comp;
      std::uint64_t code;
      int v;
    };
    std::vector<Odd> odd;
    for (int v = 0; v < nv; ++v) {
      if (deg[v] % 2 == 0) continue;
      const auto qx = static_cast<std::uint32_t>((g.vertices[v].x - x0) / span * 4294967295.0);
      const auto qy = static_cast<std::uint32_t>((g.vertices[v].y - y0) / span * 4294967295.0);
      odd.push_back({comp[v], morton(qx, qy), v});
    }
    std::sort(odd.begin(), odd.end(), [](const Odd& a, const Odd& b) {
      return a.comp != b.comp ? a.comp < b.comp : (a.code != b.code ? a.code < b.code : a.v < b.v);
    });
    for (std::size_t i = 0; i + 1 < odd.size(); i += 2) edges.emplace_back(odd[i].v, odd[i + 1].v);
  }
  // CSR adjacency.
  std::vector<int> start(nv + 1, 0);
  for (auto [a, b] : edges) ++start[a + 1], ++start[b + 1];
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<int> adj(2 * edges.size()), adj_edge(2 * edges.size());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      auto [a, b] = edges[e];
      adj[fill[a]] = b, adj_edge[fill[a]++] = static_cast<int>(e);
      adj[fill[b]] = a, adj_edge[fill[b]++] = static_cast<int>(e);
    }
  }
  std::vector<char> used(edges.size(), 0);
  std::vector<int> slot(start.begin(), start.end() - 1);
  std::vector<Polyline> out;
  std::vector<std::pair<int, int>> stack, circuit;  // (vertex, edge used to reach it)
  for (int s = 0; s < nv; ++s) {
    if (slot[s] == start[s + 1]) continue;
    // Hierholzer from s: the circuit comes out reversed, which does not matter.
    stack.assign(1, {s, -1});
    circuit.clear();
    while (!stack.empty()) {
      const int v = stack.back().first;
      int& k = slot[v];
      while (k < start[v + 1] && used[adj_edge[k]]) ++k;
      if (k == start[v + 1]) {
        circuit.push_back(stack.back());
        stack.pop_back();
        continue;
      }
      used[adj_edge[k]] = 1;
      stack.emplace_back(adj[k], adj_edge[k]);
    }
    if (circuit.size() < 2) continue;
    // Popped order is an Euler circuit v_0 .. v_m (v_m == v_0); the edge between v_i and
    // v_{i+1} is circuit[i].second.
    const std::size_t m = circuit.size() - 1;
    auto vert = [&](std::size_t i) { return g.vertices[circuit[i % m].first]; };
    auto is_virtual = [&](std::size_t i) {
      return static_cast<std::size_t>(circuit[i % m].second) >= real_edges;
    };
    auto emit = [&](Polyline&& line) {
      if (line.points.size() > 3 && snap(line.points.front()) == snap(line.points.back())) {
        line.points.pop_back();
        line.closed = true;
      }
      if (line.points.size() >= 2) out.push_back(std::move(line));
    };
    std::size_t f = m;
    for (std::size_t i = 0; i < m; ++i) {
      if (is_virtual(i)) {
        f = i;
        break;
      }
    }
    Polyline line;
    if (f == m) {  // no virtual edge: one closed circuit
      for (std::size_t i = 0; i <= m; ++i) line.points.push_back(vert(i));
      emit(std::move(line));
      continue;
    }
    // Start just after virtual edge f; cut the walk at every other virtual edge.
    line.points.push_back(vert(f + 1));
    for (std::size_t step = 1; step < m; ++step) {
      const std::size_t j = f + step;
      if (is_virtual(j)) {
        emit(std::move(line));
        line = Polyline{};
      }
      line.points.push_back(vert(j + 1));
    }
    emit(std::move(line));
  }
  return out;
}

std::vector<Polyline> chain_segments(const std::vector<Segment>& segments) {
  return euler_trails(build_graph(segments));
}

}  // namespace scribble::detail
