// bench_stipple [max_n]: stippling methods on camera.png (512^2) and on camera.png upscaled to
// 2048^2, printing n, method, iterations, wall and CPU time (CPU includes loading the image),
// the spread (std/mean) and max/mean of the
// ink of each point's own cells (power cells for cccvt) and of its ordinary Voronoi cells
// (exact integrals), and the peak RSS of a fresh process per row (fork).
// Goals from issue 3: 10,000 cccvt points on camera.png <= 2 s; 100,000 on 2048^2 <= 60 s.
#include "scribble/stipple.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scribble/density.hpp"
#include "scribble/image.hpp"
#include "support/process.hpp"

namespace {

using namespace scribble;

// Bilinear upscale by an integer factor (pixel centres aligned).
DensityMap upscale(const DensityMap& d, int f) {
  const int w = d.width() * f, h = d.height() * f;
  std::vector<double> v(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    const double sy = std::clamp((y + 0.5) / f - 0.5, 0.0, d.height() - 1.0);
    const int y0 = std::min(static_cast<int>(sy), d.height() - 2);
    const double fy = sy - y0;
    for (int x = 0; x < w; ++x) {
      const double sx = std::clamp((x + 0.5) / f - 0.5, 0.0, d.width() - 1.0);
      const int x0 = std::min(static_cast<int>(sx), d.width() - 2);
      const double fx = sx - x0;
      v[static_cast<std::size_t>(y) * w + x] =
          (1 - fy) * ((1 - fx) * d.at(x0, y0) + fx * d.at(x0 + 1, y0)) +
          fy * ((1 - fx) * d.at(x0, y0 + 1) + fx * d.at(x0 + 1, y0 + 1));
    }
  }
  return DensityMap(w, h, std::move(v));
}

struct Row {
  int n;
  int scale;
  StippleMethod method;
};

void run(const Row& row) {
  const DensityMap camera =
      darkness(load_image(std::string(SCRIBBLE_SHARED_DIR) + "/images/camera.png"));
  const DensityMap density = row.scale == 1 ? camera : upscale(camera, row.scale);
  StippleOptions o;
  o.count = row.n;
  o.method = row.method;
  const auto t0 = std::chrono::steady_clock::now();
  const StippleResult r = stipple(density, o);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const rusage ru = bench::usage();
  std::printf(
      "| %7d | %4dx%-4d | %-6s | %5d | %8.2f | %8.2f | %9.2e | %8.5f | %9.4f | %8.4f | %7.0f |\n",
      row.n, density.width(), density.height(),
      std::string(stipple_method_name(row.method)).c_str(), r.iterations, s, bench::cpu_seconds(ru),
      r.capacity_spread, r.capacity_max, r.voronoi_spread, r.voronoi_max, bench::peak_rss_mb(ru));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const int max_n = argc > 1 ? std::atoi(argv[1]) : 100000;
  const Row rows[] = {
      {10000, 1, StippleMethod::kSample}, {10000, 1, StippleMethod::kWcvt},
      {10000, 1, StippleMethod::kCccvt},  {1000, 1, StippleMethod::kCccvt},
      {100000, 4, StippleMethod::kCccvt},
  };
  std::printf(
      "| n | image | method | iter | wall s | CPU s | own std/mean | own max/mean | "
      "Voronoi std/mean | Voronoi max/mean | peak RSS MB |\n");
  std::printf("| ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  std::fflush(stdout);
  for (const Row& row : rows) {
    if (row.n > max_n) continue;
    bench::run_isolated(std::to_string(row.n).c_str(), [&] { run(row); });
  }
  return 0;
}
