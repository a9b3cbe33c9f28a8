// Our tour solver against Concorde's linkern, side by side, by instance class: for every file,
// budget and seed, one run of `scribble tsp FILE --time T --seed S` and then one of
// `linkern -Q -s S -t T' -R 1000000000 FILE` (T' below), alternately, in fresh processes, so that a
// drift in the machine's speed hits both alike. Both tours are read back and measured here under
// the file's own distance (neither program's printed length is trusted).
//
//   bench_tsp_versus --linkern PATH [--scribble PATH] [--budgets 1,10] [--seeds 1,2,3]
//                    [--optima FILE] FILE.tsp ...
//
// The linkern binary comes from --linkern or the LINKERN environment variable (Concorde's
// LINKERN/linkern, built outside this repository, see docs/tsp.md); without one the program
// says so and exits with status 2. Test files: bench_tsp --write-classes DIR and the TSPLIB
// files in ../shared/data.
//
// Prints two Markdown tables on stdout, per instance and per class: the mean % over a
// reference of the seeds for each solver and their difference (ours - linkern, negative = we
// are shorter). The reference is the proven optimum where optima.tsv has the instance, the
// Beardwood-Halton-Hammersley estimate 0.7124 sqrt(n A) (A = bounding box) for uniform
// instances, otherwise the best tour either solver found on that instance in this run (over
// all budgets and seeds). Progress goes to stderr, one line a run.
//
// Equal budgets: --time bounds our whole solve (file reading excluded), linkern's -t only its
// first local search and kick loop (its k-d tree, candidate set and starting tour come on top:
// 0.01-0.1 s at 1-15k cities, over a second at 10^5). So each instance first gets one
// calibration run of linkern, whose printed "Time to ..." lines give that setup time s, and
// linkern then runs with -t max(T - s, 0.01); the wall columns show what each run took (either
// program overshoots where its construction alone exceeds T). linkern's default kick count
// (-R) is n, so -R is set out of reach and only -t stops it.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "scribble/error.hpp"
#include "scribble/tsp.hpp"
#include "support/args.hpp"

namespace {

namespace fs = std::filesystem;

using scribble::bench::parse_list;

// Instance classes: TSPLIB files by name, generated ones by the first letter bench_tsp
// --write-classes gives them.
struct ClassRule {
  std::string_view match;  // a whole file stem, or a one-letter prefix
  bool prefix;
  std::string_view name;
};
constexpr ClassRule kClasses[] = {
    {"usa13509", false, "national (TSPLIB)"},
    {"brd14051", false, "national (TSPLIB)"},
    {"d15112", false, "national (TSPLIB)"},
    {"fnl4461", false, "national (TSPLIB)"},
    {"pr1002", false, "drilling/VLSI (TSPLIB)"},
    {"pr2392", false, "drilling/VLSI (TSPLIB)"},
    {"pcb3038", false, "drilling/VLSI (TSPLIB)"},
    {"rl5915", false, "drilling/VLSI (TSPLIB)"},
    {"E", true, "uniform"},
    {"C", true, "clustered"},
    {"P", true, "drilling/PLA-like"},
    {"S", true, "stipple"},
};

std::string class_of(const std::string& stem) {
  for (const ClassRule& r : kClasses)
    if (r.prefix ? stem.rfind(r.match, 0) == 0 : stem == r.match) return std::string(r.name);
  return "other";
}

// Runs `cmd` through the shell; its stdout (and stderr, merged by the caller) and wall time.
struct Run {
  std::string output;
  double seconds = 0.0;
  int status = 0;
};
Run run(const std::string& cmd) {
  Run r;
  const auto t0 = std::chrono::steady_clock::now();
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw scribble::Error("bench_tsp_versus", "popen failed: " + cmd);
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) r.output += buf;
  r.status = pclose(pipe);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// linkern -o writes the tour as an edge list: "n m", then m lines "a b length", 0-based.
std::vector<int> read_edge_list_tour(const std::string& path, int n) {
  std::ifstream in(path);
  int nodes = 0, edges = 0;
  if (!(in >> nodes >> edges) || nodes != n || edges != n)
    throw scribble::Error(path, "not an edge list of " + std::to_string(n) + " edges");
  std::vector<std::vector<int>> adj(static_cast<std::size_t>(n));
  for (int e = 0; e < n; ++e) {
    int a = 0, b = 0;
    long long w = 0;
    if (!(in >> a >> b >> w) || a < 0 || b < 0 || a >= n || b >= n)
      throw scribble::Error(path, "bad edge " + std::to_string(e));
    adj[static_cast<std::size_t>(a)].push_back(b);
    adj[static_cast<std::size_t>(b)].push_back(a);
  }
  std::vector<int> order{0};
  int prev = -1, cur = 0;
  for (int k = 1; k < n; ++k) {
    const auto& nb = adj[static_cast<std::size_t>(cur)];
    if (nb.size() != 2) throw scribble::Error(path, "a city without two tour edges");
    const int next = nb[0] != prev ? nb[0] : nb[1];
    prev = cur;
    cur = next;
    order.push_back(cur);
  }
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i)
    if (sorted[static_cast<std::size_t>(i)] != i) throw scribble::Error(path, "not one cycle");
  return order;
}

// linkern's setup before its -t clock starts: the sum of the "Time to build kdtree", "Time to
// find quad 3-nearest" and "Time to grow tour" lines of a verbose run with a negligible -t.
double linkern_setup(const std::string& linkern, const std::string& file, const fs::path& tmp) {
  const Run r = run("'" + linkern + "' -s 1 -t 0.001 -R 1000000000 -o '" +
                    (tmp / "calibrate.tour").string() + "' '" + file + "' 2>&1");
  if (r.status != 0) throw scribble::Error(file, "linkern failed:\n" + r.output);
  double setup = 0.0;
  std::istringstream in(r.output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("Time to ", 0) == 0) setup += std::stod(line.substr(line.rfind(':') + 1));
  return setup;
}

struct Pair {
  double ours = 0.0, linkern = 0.0;            // tour lengths
  double ours_wall = 0.0, linkern_wall = 0.0;  // seconds
};

struct Instance {
  std::string stem, cls, ref_kind;
  std::size_t n = 0;
  double ref = 0.0;
  double linkern_setup = 0.0;                // seconds, taken off linkern's -t
  std::map<double, std::vector<Pair>> runs;  // by budget, one pair per seed
};

std::map<std::string, double> read_optima(const std::string& path) {
  std::map<std::string, double> out;
  std::ifstream in(path);
  std::string name;
  double opt = 0.0;
  while (in >> name >> opt) out[name] = opt;
  return out;
}

double bhh(const scribble::TsplibProblem& p) {
  double x0 = p.points[0].x, x1 = x0, y0 = p.points[0].y, y1 = y0;
  for (const auto& q : p.points) {
    x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
    y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  }
  return 0.7124 * std::sqrt(static_cast<double>(p.points.size()) * (x1 - x0) * (y1 - y0));
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

struct Config {
  std::string linkern, scribble;
  std::vector<double> budgets{1.0, 10.0};
  std::vector<double> seeds{1, 2, 3};
};

Instance measure(const std::string& file, const Config& cfg,
                 const std::map<std::string, double>& optima, const fs::path& tmp) {
  const scribble::TsplibProblem problem = scribble::read_tsplib(file);
  Instance inst;
  inst.stem = fs::path(file).stem().string();
  inst.cls = class_of(inst.stem);
  inst.n = problem.points.size();
  const int n = static_cast<int>(inst.n);
  const std::string ours_tour = (tmp / "ours.tour").string();
  const std::string lk_tour = (tmp / "linkern.tour").string();
  inst.linkern_setup = linkern_setup(cfg.linkern, file, tmp);
  for (double budget : cfg.budgets) {
    for (double seed_value : cfg.seeds) {
      const auto seed = static_cast<long long>(seed_value);
      char b[32], lb[32];
      std::snprintf(b, sizeof b, "%g", budget);
      std::snprintf(lb, sizeof lb, "%.3f", std::max(budget - inst.linkern_setup, 0.01));
      const std::string s = std::to_string(seed);
      Pair p;
      fs::remove(ours_tour);
      const Run a = run(quote(cfg.scribble) + " tsp " + quote(file) + " --time " + b + " --seed " +
                        s + " -o " + quote(ours_tour) + " 2>&1");
      if (a.status != 0) throw scribble::Error(file, "scribble tsp failed:\n" + a.output);
      p.ours = static_cast<double>(
          scribble::tour_length(problem, scribble::read_tsplib_tour(ours_tour, inst.n)));
      p.ours_wall = a.seconds;
      fs::remove(lk_tour);
      const Run l = run(quote(cfg.linkern) + " -Q -s " + s + " -t " + lb + " -R 1000000000 -o " +
                        quote(lk_tour) + " " + quote(file) + " 2>&1");
      if (l.status != 0) throw scribble::Error(file, "linkern failed:\n" + l.output);
      p.linkern =
          static_cast<double>(scribble::tour_length(problem, read_edge_list_tour(lk_tour, n)));
      p.linkern_wall = l.seconds;
      std::fprintf(stderr, "%s budget %s seed %s: ours %.0f (%.2f s), linkern %.0f (%.2f s)\n",
                   inst.stem.c_str(), b, s.c_str(), p.ours, p.ours_wall, p.linkern, p.linkern_wall);
      inst.runs[budget].push_back(p);
    }
  }
  if (const auto it = optima.find(inst.stem); it != optima.end()) {
    inst.ref = it->second, inst.ref_kind = "optimum";
  } else if (inst.cls == "uniform") {
    inst.ref = bhh(problem), inst.ref_kind = "BHH";
  } else {
    inst.ref = HUGE_VAL, inst.ref_kind = "best seen";
    for (const auto& [budget, pairs] : inst.runs)
      for (const Pair& p : pairs) inst.ref = std::min({inst.ref, p.ours, p.linkern});
  }
  return inst;
}

struct Means {
  double ours = 0.0, linkern = 0.0, ours_wall = 0.0, linkern_wall = 0.0;
  int ours_better = 0, linkern_better = 0, count = 0;
};
Means means(const Instance& inst, const std::vector<Pair>& pairs) {
  Means m;
  for (const Pair& p : pairs) {
    m.ours += 100.0 * (p.ours / inst.ref - 1.0);
    m.linkern += 100.0 * (p.linkern / inst.ref - 1.0);
    m.ours_wall += p.ours_wall, m.linkern_wall += p.linkern_wall;
    m.ours_better += p.ours < p.linkern, m.linkern_better += p.linkern < p.ours;
    ++m.count;
  }
  const double k = std::max(1, m.count);
  m.ours /= k, m.linkern /= k, m.ours_wall /= k, m.linkern_wall /= k;
  return m;
}

void print_tables(const std::vector<Instance>& all) {
  std::printf(
      "| class | instance | n | budget s | reference | ours %% | linkern %% | ours − linkern |"
      " shorter: ours / linkern | wall s: ours / linkern | linkern setup s |\n"
      "| --- | --- | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  // class -> budget -> (sum of ours, sum of linkern, instances)
  std::map<std::string, std::map<double, std::vector<Means>>> by_class;
  for (const Instance& inst : all)
    for (const auto& [budget, pairs] : inst.runs) {
      const Means m = means(inst, pairs);
      by_class[inst.cls][budget].push_back(m);
      std::printf(
          "| %s | %s | %zu | %g | %s | %.3f | %.3f | %+.3f | %d / %d of %d | %.2f / %.2f | %.2f "
          "|\n",
          inst.cls.c_str(), inst.stem.c_str(), inst.n, budget, inst.ref_kind.c_str(), m.ours,
          m.linkern, m.ours - m.linkern, m.ours_better, m.linkern_better, m.count, m.ours_wall,
          m.linkern_wall, inst.linkern_setup);
    }
  std::printf(
      "\n| class | budget s | instances | ours %% | linkern %% | ours − linkern |\n"
      "| --- | ---: | ---: | ---: | ---: | ---: |\n");
  for (const auto& [cls, budgets] : by_class)
    for (const auto& [budget, ms] : budgets) {
      double o = 0.0, l = 0.0;
      for (const Means& m : ms) o += m.ours, l += m.linkern;
      const double k = static_cast<double>(ms.size());
      std::printf("| %s | %g | %zu | %.3f | %.3f | %+.3f |\n", cls.c_str(), budget, ms.size(),
                  o / k, l / k, (o - l) / k);
    }
}

// The scribble CLI next to this benchmark (build/<preset>/bench/bench_tsp_versus -> ../scribble).
std::string default_scribble() {
  std::error_code ec;
  const auto self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("scribble") : (self.parent_path().parent_path() / "scribble").string();
}

}  // namespace

int main(int argc, char** argv) {
  Config cfg;
  cfg.scribble = default_scribble();
  if (const char* env = std::getenv("LINKERN")) cfg.linkern = env;
  std::string optima_path = std::string(SCRIBBLE_SHARED_DIR) + "/data/optima.tsv";
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--linkern" && i + 1 < argc)
      cfg.linkern = argv[++i];
    else if (a == "--scribble" && i + 1 < argc)
      cfg.scribble = argv[++i];
    else if (a == "--budgets" && i + 1 < argc)
      cfg.budgets = parse_list(argv[++i]);
    else if (a == "--seeds" && i + 1 < argc)
      cfg.seeds = parse_list(argv[++i]);
    else if (a == "--optima" && i + 1 < argc)
      optima_path = argv[++i];
    else if (!a.empty() && a[0] != '-')
      files.push_back(a);
    else {
      std::fprintf(stderr,
                   "usage: bench_tsp_versus --linkern PATH [--scribble PATH] [--budgets 1,10] "
                   "[--seeds 1,2,3] [--optima FILE] FILE.tsp ...\n");
      return 2;
    }
  }
  if (cfg.linkern.empty()) {
    std::fprintf(stderr,
                 "bench_tsp_versus: no linkern: pass --linkern PATH or set LINKERN to Concorde's "
                 "LINKERN/linkern, built outside this repository (docs/tsp.md)\n");
    return 2;
  }
  for (const std::string& exe : {cfg.linkern, cfg.scribble})
    if (access(exe.c_str(), X_OK) != 0) {
      std::fprintf(stderr, "bench_tsp_versus: %s: not an executable file\n", exe.c_str());
      return 2;
    }
  if (files.empty()) {
    std::fprintf(stderr, "bench_tsp_versus: no .tsp files given\n");
    return 2;
  }
  const fs::path tmp = fs::temp_directory_path() / ("bench_tsp_versus." + std::to_string(getpid()));
  fs::create_directories(tmp);
  const auto optima = read_optima(optima_path);
  std::vector<Instance> all;
  try {
    for (const std::string& f : files) all.push_back(measure(f, cfg, optima, tmp));
  } catch (const scribble::Error& e) {
    std::fprintf(stderr, "bench_tsp_versus: %s\n", e.what());
    fs::remove_all(tmp);
    return 1;
  }
  fs::remove_all(tmp);
  print_tables(all);
  return 0;
}
