// Benchmark: recursive division of the sample image (512x512, pre-processed at contrast 8)
// into 14,000 equal-ink rectangles, and each RD style drawn from it.
//   bench_rd [repeats]   (default 20; prints the median)
#include "scribble/rd.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scribble/preprocess.hpp"

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

template <typename F>
double median_seconds(int repeats, F f) {
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const double t0 = now();
    f();
    t.push_back(now() - t0);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace scribble;
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  const DensityMap d = preprocess(darkness(sample_image()), PreprocessOptions{8.0, 2.0});
  std::printf("recursive division, 512x512 sample, contrast 8, median of %d runs\n", repeats);
  std::printf("%-16s %8s %10s\n", "step", "n", "ms");
  for (int n : {1000, 14000, 100000}) {
    const double td = median_seconds(repeats, [&] { divide(d, n); });
    std::printf("%-16s %8d %10.2f\n", "divide", n, 1e3 * td);
    const Division div = divide(d, n);
    for (const StyleInfo& s : styles()) {
      if (s.family != StyleFamily::kDensityDivision) continue;
      const double ts = median_seconds(repeats, [&] { rd_drawing(div, s.style); });
      std::printf("%-16s %8d %10.2f\n", std::string(s.name).c_str(), n, 1e3 * ts);
    }
  }
  return 0;
}
