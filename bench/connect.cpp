// Benchmark: connect styles on uniform random points (10k / 100k / 1M), with a baseline of
// bare CGAL Delaunay + Kruskal measured in the same run.
//   bench_connect [max_n]       (default 1000000)
// Prints: style, n, seconds, segments, polylines, peak RSS.
#include "scribble/connect.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Dt = CGAL::Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb>>;

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// The baseline: CGAL Delaunay, collect edges, sort by length, union-find.
double baseline_mst(const std::vector<scribble::Point>& pts) {
  std::vector<std::pair<K::Point_2, int>> in;
  in.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    in.emplace_back(K::Point_2(pts[i].x, pts[i].y), static_cast<int>(i));
  Dt dt(in.begin(), in.end());
  struct E {
    double len;
    int a, b;
  };
  std::vector<E> edges;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    auto va = e->first->vertex(Dt::cw(e->second)), vb = e->first->vertex(Dt::ccw(e->second));
    const double dx = va->point().x() - vb->point().x(), dy = va->point().y() - vb->point().y();
    edges.push_back({std::sqrt(dx * dx + dy * dy), va->info(), vb->info()});
  }
  std::sort(edges.begin(), edges.end(), [](const E& x, const E& y) { return x.len < y.len; });
  std::vector<int> parent(pts.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  double total = 0.0;
  for (const E& e : edges) {
    const int a = root(e.a), b = root(e.b);
    if (a != b) parent[a] = b, total += e.len;
  }
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  const long max_n = argc > 1 ? std::atol(argv[1]) : 1000000;
  std::printf("connect benchmark (uniform random points in 1000x1000)\n");
  std::printf("%-12s %9s %9s %11s %10s %9s\n", "style", "n", "seconds", "segments", "polylines",
              "rss MB");
  for (long n : {10000L, 100000L, 1000000L}) {
    if (n > max_n) break;
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1000.0);
    std::vector<scribble::Point> pts(static_cast<std::size_t>(n));
    for (auto& p : pts) p = {u(rng), u(rng)};
    double t0 = now();
    const double base_len = baseline_mst(pts);
    const double base = now() - t0;
    std::printf("%-12s %9ld %9.3f %11s %10s %9.0f\n", "cgal+kruskal", n, base, "-", "-",
                peak_rss_mb());
    for (const scribble::StyleInfo& info : scribble::styles()) {
      // The triangulation styles (the tour has its own bench, bench_tsp).
      if (info.family != scribble::StyleFamily::kPointGraph || info.one_stroke) continue;
      const scribble::Style s = info.style;
      scribble::ConnectOptions o;
      o.style = s;
      t0 = now();
      const scribble::Drawing d = scribble::connect(pts, 1000.0, 1000.0, o);
      const double t = now() - t0;
      std::printf("%-12s %9ld %9.3f %11zu %10zu %9.0f",
                  std::string(scribble::style_name(s)).c_str(), n, t, scribble::segment_count(d),
                  d.lines.size(), peak_rss_mb());
      if (s == scribble::Style::kMst) {
        std::printf("   (%.2fx baseline, length %.6g vs %.6g)", t / base, scribble::total_length(d),
                    base_len);
      }
      std::printf("\n");
    }
  }
  return 0;
}
