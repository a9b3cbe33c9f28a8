// Tour solver benchmark: % above the optimum and wall time on TSPLIB instances
// (../shared/data/*.tsp, optima in optima.tsv) at several time budgets, plus random uniform and
// clustered instances (no known optimum: uniform is compared with the Beardwood-Halton-Hammersley
// estimate 0.7124 sqrt(n A), clustered with the tour after construction + the first local
// search).
//
//   bench_tsp [--budgets 0.1,1,10] [--only NAME] [--random N] [--seed S] [--kicks K]
//             [--no-tsplib]
//
// --kicks K stops every run after K kicks (the budget is then only an upper bound), for
// machine-independent tours; "cpu s" is the process CPU time of the run.
// Prints a Markdown table. Single-threaded; the time is wall time of the whole solve.
#include "scribble/tsp.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "scribble/error.hpp"
#include "support/process.hpp"

namespace {

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stod(item));
  return out;
}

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

double cpu_seconds() { return scribble::bench::cpu_seconds(scribble::bench::usage()); }

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> budgets{0.1, 1.0, 10.0};
  std::string only;
  int random_n = 0;
  std::uint64_t seed = 1;
  std::int64_t kicks = -1;
  bool tsplib = true;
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
    else {
      std::fprintf(stderr,
                   "usage: bench_tsp [--budgets 0.1,1,10] [--only NAME] [--random N] "
                   "[--seed S] [--kicks K] [--no-tsplib]\n");
      return 2;
    }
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
