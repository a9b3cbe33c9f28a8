// Tour solver benchmark: % above the optimum and wall time on TSPLIB instances
// (../shared/data/*.tsp, optima in optima.tsv) at several time budgets, plus random uniform and
// clustered instances (no known optimum: uniform is compared with the Beardwood-Halton-Hammersley
// estimate 0.7124 sqrt(n A), clustered with the tour after construction + the first local
// search).
//
//   bench_tsp [--budgets 0.1,1,10] [--only NAME] [--random N] [--seed S] [--kicks K]
//             [--no-tsplib]
//   bench_tsp --write-classes DIR [--sizes 1000,10000,100000] [--seed S] [--instances K]
//             [--scribble PATH] [--image PATH]
//
// --kicks K stops every run after K kicks (the budget is then only an upper bound), for
// machine-independent tours; "cpu s" is the process CPU time of the run.
// Prints a Markdown table. Single-threaded; the time is wall time of the whole solve.
//
// --write-classes writes the test set by instance class as TSPLIB EUC_2D files with integer
// coordinates, for bench_tsp_versus (our solver against Concorde's linkern), one file per class
// and size: E<n>.tsp uniform (DIMACS E: 10^6 square), C<n>.tsp clustered (DIMACS C, as
// random_clustered), P<n>.tsp drilling / PLA-like (random_drilling), and S<n>.tsp stipples of
// the image (`scribble stipple IMAGE -n <n>`, run as a child process; skipped with a message
// when the scribble binary is not found). The files are a pure function of (sizes, seed).
// --instances K writes K of each, seeds S .. S + K - 1, as <class><n>s<seed>.tsp: judge a
// change to construction or the first local search on several instances, not several seeds
// of one (the seed of a solve varies only its kicks).
#include "scribble/tsp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "scribble/error.hpp"
#include "support/args.hpp"
#include "support/process.hpp"

namespace {

using scribble::bench::parse_list;

std::uint64_t mix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double uniform(std::uint64_t& s) { return static_cast<double>(mix(s) >> 11) * 0x1.0p-53; }

std::vector<scribble::Point> random_uniform(int n, std::uint64_t seed) {
  std::vector<scribble::Point> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = {uniform(seed) * 1e6, uniform(seed) * 1e6};
  return p;
}

// DIMACS-challenge style clustered instance: n/100 centres, normal spread around them.
std::vector<scribble::Point> random_clustered(int n, std::uint64_t seed) {
  const int centres = std::max(1, n / 100);
  std::vector<scribble::Point> c(static_cast<std::size_t>(centres));
  for (auto& q : c) q = {uniform(seed) * 1e6, uniform(seed) * 1e6};
  const double sigma = 1e6 / std::sqrt(static_cast<double>(n));
  std::vector<scribble::Point> p(static_cast<std::size_t>(n));
  for (auto& q : p) {
    const auto& m = c[mix(seed) % static_cast<std::uint64_t>(centres)];
    const double u = std::max(uniform(seed), 1e-300), v = uniform(seed);
    const double r = sigma * std::sqrt(-2.0 * std::log(u));
    q = {m.x + r * std::cos(6.283185307179586 * v), m.y + r * std::sin(6.283185307179586 * v)};
  }
  return p;
}

// Drilling / PLA-like instance (TSPLIB's pla*, pcb*, d*): rectangular blocks of holes on a
// common pitch, each a few rows of evenly spaced holes broken into runs by gaps, the blocks
// scattered over a 10^6 square with wide empty channels between them. Long collinear runs with
// many equal edge lengths, and big jumps between blocks: the structure where quadrant
// neighbours and kicks that move whole runs matter.
std::vector<scribble::Point> random_drilling(int n, std::uint64_t seed) {
  constexpr double kPitch = 100.0;
  constexpr std::uint64_t kSide = 10000;  // block origins on a 10^4 x 10^4 grid of pitches
  std::vector<scribble::Point> p;
  p.reserve(static_cast<std::size_t>(n));
  while (static_cast<int>(p.size()) < n) {
    const double x0 = static_cast<double>(mix(seed) % kSide) * kPitch;
    const double y0 = static_cast<double>(mix(seed) % kSide) * kPitch;
    const int cols = 20 + static_cast<int>(mix(seed) % 181);                 // 20..200 holes a row
    const int rows = 2 + static_cast<int>(mix(seed) % 11);                   // 2..12 rows
    const double row_gap = kPitch * static_cast<double>(2 + mix(seed) % 4);  // 2..5 pitches
    for (int r = 0; r < rows && static_cast<int>(p.size()) < n; ++r) {
      int c = 0;
      while (c < cols && static_cast<int>(p.size()) < n) {
        const int run = 3 + static_cast<int>(mix(seed) % 60);
        for (int k = 0; k < run && c < cols && static_cast<int>(p.size()) < n; ++k, ++c)
          p.push_back({x0 + kPitch * c, y0 + row_gap * r});
        c += static_cast<int>(mix(seed) % 12);  // a gap of 0..11 missing holes
      }
    }
  }
  return p;
}

// Rounds to integers and drops repeated points (blocks of a drilling instance may overlap), so
// every solver sees the same distinct cities.
std::vector<scribble::Point> integer_distinct(std::vector<scribble::Point> p) {
  for (auto& q : p) q = {std::round(q.x), std::round(q.y)};
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end(),
                      [](const auto& a, const auto& b) { return a.x == b.x && a.y == b.y; }),
          p.end());
  return p;
}

void write_instance(const std::string& path, const std::string& name,
                    std::vector<scribble::Point> points, const std::string& comment) {
  scribble::TsplibProblem problem;
  problem.name = name;
  problem.points = integer_distinct(std::move(points));
  scribble::write_tsplib_problem(path, problem, comment);
  std::printf("%s: %zu cities (%s)\n", path.c_str(), problem.points.size(), comment.c_str());
}

// The scribble CLI next to this benchmark (build/<preset>/bench/bench_tsp -> ../scribble).
std::string default_scribble() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("scribble") : (self.parent_path().parent_path() / "scribble").string();
}

int write_classes(const std::string& dir, const std::vector<double>& sizes, std::uint64_t seed,
                  const std::string& scribble_cli, const std::string& image,
                  const std::string& suffix) {
  std::filesystem::create_directories(dir);
  const std::string tag = " (bench_tsp --write-classes, seed " + std::to_string(seed) + ")";
  for (double size : sizes) {
    const int n = static_cast<int>(size);
    const std::string ns = std::to_string(n) + suffix;
    write_instance(dir + "/E" + ns + ".tsp", "E" + ns, random_uniform(n, seed),
                   "uniform in a 1e6 square" + tag);
    write_instance(dir + "/C" + ns + ".tsp", "C" + ns, random_clustered(n, seed),
                   "DIMACS-style clustered, n/100 normal clusters" + tag);
    write_instance(dir + "/P" + ns + ".tsp", "P" + ns, random_drilling(n, seed),
                   "drilling / PLA-like blocks of hole rows" + tag);
    if (!std::filesystem::exists(scribble_cli) || !std::filesystem::exists(image)) {
      std::printf("S%s.tsp skipped: %s or %s not found (pass --scribble / --image)\n", ns.c_str(),
                  scribble_cli.c_str(), image.c_str());
      continue;
    }
    const std::string out = dir + "/S" + ns + ".tsp";
    const std::string cmd = "'" + scribble_cli + "' stipple '" + image + "' -n " +
                            std::to_string(n) + " --seed " + std::to_string(seed) +
                            " --threads 1 -o '" + out + "' 2>/dev/null";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "bench_tsp: %s: failed\n", cmd.c_str());
      return 1;
    }
    std::printf("%s: %d stipples of %s\n", out.c_str(), n, image.c_str());
  }
  return 0;
}

// K instances per class and size, seeds seed .. seed + K - 1, named <class><n>s<seed>.tsp
// (bench_tsp_versus keys instances by file stem); one instance keeps the plain names.
int write_classes(const std::string& dir, const std::vector<double>& sizes, std::uint64_t seed,
                  int instances, const std::string& scribble_cli, const std::string& image) {
  if (instances == 1) return write_classes(dir, sizes, seed, scribble_cli, image, "");
  for (int i = 0; i < instances; ++i) {
    const std::uint64_t s = seed + static_cast<std::uint64_t>(i);
    std::string suffix = "s";
    suffix += std::to_string(s);
    if (const int rc = write_classes(dir, sizes, s, scribble_cli, image, suffix)) return rc;
  }
  return 0;
}

double cpu_seconds() { return scribble::bench::cpu_seconds(scribble::bench::usage()); }

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> budgets{0.1, 1.0, 10.0};
  std::string only;
  int random_n = 0;
  std::uint64_t seed = 1;
  std::int64_t kicks = -1;
  bool tsplib = true;
  std::string classes_dir, scribble_cli = default_scribble();
  std::string image = std::string(SCRIBBLE_SHARED_DIR) + "/images/retina.jpg";
  std::vector<double> sizes{1000, 10000, 100000};
  int instances = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--budgets" && i + 1 < argc)
      budgets = parse_list(argv[++i]);
    else if (a == "--only" && i + 1 < argc)
      only = argv[++i];
    else if (a == "--random" && i + 1 < argc)
      random_n = std::stoi(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      seed = std::stoull(argv[++i]);
    else if (a == "--kicks" && i + 1 < argc)
      kicks = std::stoll(argv[++i]);
    else if (a == "--no-tsplib")
      tsplib = false;
    else if (a == "--write-classes" && i + 1 < argc)
      classes_dir = argv[++i];
    else if (a == "--instances" && i + 1 < argc)
      instances = std::stoi(argv[++i]);
    else if (a == "--sizes" && i + 1 < argc)
      sizes = parse_list(argv[++i]);
    else if (a == "--scribble" && i + 1 < argc)
      scribble_cli = argv[++i];
    else if (a == "--image" && i + 1 < argc)
      image = argv[++i];
    else {
      std::fprintf(stderr,
                   "usage: bench_tsp [--budgets 0.1,1,10] [--only NAME] [--random N] "
                   "[--seed S] [--kicks K] [--no-tsplib]\n"
                   "       bench_tsp --write-classes DIR [--sizes 1000,10000,100000] [--seed S] "
                   "[--instances K] [--scribble PATH] [--image PATH]\n");
      return 2;
    }
  }
  if (instances < 1) {
    std::fprintf(stderr, "bench_tsp: --instances: must be at least 1\n");
    return 2;
  }
  if (!classes_dir.empty()) {
    return write_classes(classes_dir, sizes, seed, instances, scribble_cli, image);
  }
  const std::string dir = std::string(SCRIBBLE_SHARED_DIR) + "/data/";
  std::printf("| instance | n | budget s | length | %% above opt | time s | cpu s | kicks |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  if (tsplib) {
    std::ifstream optima(dir + "optima.tsv");
    std::string name;
    double opt = 0.0;
    while (optima >> name >> opt) {
      if (!only.empty() && name != only) continue;
      const scribble::TsplibProblem problem = scribble::read_tsplib(dir + name + ".tsp");
      for (double budget : budgets) {
        scribble::TourOptions options;
        options.time_limit = budget;
        options.seed = seed;
        options.max_kicks = kicks;
        const double cpu0 = cpu_seconds();
        const scribble::TourResult r = scribble::solve_tsplib(problem, options);
        const double cpu = cpu_seconds() - cpu0;
        const auto len = scribble::tour_length(problem, r.order);
        std::printf("| %s | %zu | %g | %lld | %.2f | %.2f | %.2f | %lld |\n", name.c_str(),
                    problem.points.size(), budget, static_cast<long long>(len),
                    100.0 * (static_cast<double>(len) / opt - 1.0), r.seconds, cpu,
                    static_cast<long long>(r.kicks));
        std::fflush(stdout);
      }
    }
  }
  if (random_n > 0) {
    for (int kind = 0; kind < 2; ++kind) {
      const auto points =
          kind == 0 ? random_uniform(random_n, seed) : random_clustered(random_n, seed);
      const double bhh = 0.7124 * std::sqrt(static_cast<double>(random_n) * 1e12);
      for (double budget : budgets) {
        scribble::TourOptions options;
        options.time_limit = budget;
        options.seed = seed;
        options.max_kicks = kicks;
        const double cpu0 = cpu_seconds();
        const scribble::TourResult r = scribble::solve_tour_result(points, options);
        const double cpu = cpu_seconds() - cpu0;
        const double ref = kind == 0 ? bhh : r.initial_length;
        std::printf("| %s | %d | %g | %.0f | %.2f%s | %.2f | %.2f | %lld |\n",
                    kind == 0 ? "uniform" : "clustered", random_n, budget, r.length,
                    100.0 * (r.length / ref - 1.0), kind == 0 ? " (vs BHH)" : " (vs initial)",
                    r.seconds, cpu, static_cast<long long>(r.kicks));
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
