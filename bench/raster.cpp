// Benchmark: the tiled coverage rasteriser (issue 14) on drawings built in memory, rasterised
// as `evaluate` does onto a 512 x 512 grid at 4 x 4 samples. Rows: a 10k-vertex random tour
// (normal work), random walks of 500k and 5M steps (0.3 px pen, the long path), a
// 198,600-segment zig-zag across the frame (1 px pen: buried in ink, skipped after samples)
// and the same with a 0.05 px pen (never solid: over the default budget, a clean error). Wall
// and CPU time, peak RSS of a fresh process per row (fork), predicted work (from the error of a
// zero budget), ink, outcome.
//   bench_raster [max_vertices]   (default 5000000)
#include "scribble/raster.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "scribble/error.hpp"
#include "scribble/evaluate.hpp"
#include "support/process.hpp"

namespace {

using namespace scribble;

struct Row {
  const char* name;
  int vertices;
  double pen;  // px
  int kind;    // 0 tour, 1 walk, 2 zig-zag
};

Drawing make(const Row& row) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Drawing d;
  d.width = d.height = 512;
  d.line_width = row.pen;
  Polyline line;
  line.points.reserve(static_cast<std::size_t>(row.vertices));
  Point p{256.0, 256.0};
  for (int i = 0; i < row.vertices; ++i) {
    if (row.kind == 0) {
      p = {512.0 * u(rng), 512.0 * u(rng)};
    } else if (row.kind == 1) {  // steps of up to 2 px, reflected at the frame
      p.x = std::abs(p.x + 4.0 * u(rng) - 2.0);
      p.y = std::abs(p.y + 4.0 * u(rng) - 2.0);
      p = {p.x > 512.0 ? 1024.0 - p.x : p.x, p.y > 512.0 ? 1024.0 - p.y : p.y};
    } else {
      p = {i % 2 ? 492.0 + 20.0 * u(rng) : 20.0 * u(rng), 512.0 * u(rng)};
    }
    line.points.push_back(p);
  }
  if (row.kind == 0) {  // a tour, not a scribble: sort into 40 horizontal lanes, snaking
    std::sort(line.points.begin(), line.points.end(), [](const Point& a, const Point& b) {
      const int la = static_cast<int>(a.y / 12.8), lb = static_cast<int>(b.y / 12.8);
      if (la != lb) return la < lb;
      return la % 2 ? a.x > b.x : a.x < b.x;
    });
  }
  d.lines.push_back(std::move(line));
  return d;
}

void run(const Row& row) {
  const Drawing d = make(row);
  std::string predicted = "?";
  try {
    RasterOptions zero;
    zero.max_work = 0.0;
    rasterize_on_grid(d, 512, 512, zero);
  } catch (const Error& e) {
    const std::string& why = e.reason();
    const auto at = why.find("about ");
    if (at != std::string::npos) predicted = why.substr(at + 6, why.find(' ', at + 6) - at - 6);
  }
  const rusage before = bench::usage();
  const auto t0 = std::chrono::steady_clock::now();
  std::string outcome = "ok";
  double ink = 0.0;
  try {
    ink = rasterize_on_grid(d, 512, 512, 4).total();
  } catch (const Error& e) {
    outcome = e.reason().substr(0, 40) + "...";
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const rusage ru = bench::usage();
  std::printf("| %-18s | %9d | %5.2f | %9s | %7.2f | %7.2f | %7.0f | %9.0f | %s |\n", row.name,
              row.vertices, row.pen, predicted.c_str(), s,
              bench::cpu_seconds(ru) - bench::cpu_seconds(before), bench::peak_rss_mb(ru), ink,
              outcome.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const int max_vertices = argc > 1 ? std::atoi(argv[1]) : 5000000;
  const Row rows[] = {
      {"tour 10k", 10000, 1.8, 0},
      {"walk 500k", 500000, 0.3, 1},
      {"walk 5M", 5000000, 0.3, 1},
      {"zig-zag", 198600, 1.0, 2},
      {"zig-zag, thin pen", 198600, 0.05, 2},
  };
  std::printf("coverage rasteriser, 512 x 512 grid, 4 x 4 samples, default budget %.3g\n",
              kDefaultRasterWork);
  std::printf(
      "| drawing | vertices | pen px | predicted | wall s | CPU s | peak RSS MB | ink px^2 | "
      "outcome |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n");
  std::fflush(stdout);
  for (const Row& row : rows) {
    if (row.vertices > max_vertices) continue;
    bench::run_isolated(row.name, [&] { run(row); });
  }
  return 0;
}
