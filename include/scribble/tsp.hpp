// Travelling-salesman tours through point sets (TSP Art), and TSPLIB files for benchmarking the
// solver against the rest of the field. Algorithm and measurements: docs/tsp.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scribble/geometry.hpp"
#include "scribble/progress.hpp"

namespace scribble {

struct TourOptions {
  // Upper bound on the wall-clock seconds of the whole solve. Construction and the first local
  // search always run to completion (~20 s at 1M cities on a 2-core machine); the kick phase
  // stops after `max_kicks` kicks or early enough for what follows it (the join of the two
  // halves from 50,000 cities, see threads, and the uncrossing) to end within the budget.
  double time_limit = 1.0;
  // Kicks (perturbation + local re-optimisation) of the improvement phase; -1 = as many as
  // kicks_per_point gives, or no limit (stop at time_limit only) when that is 0. The tour is a
  // pure function of (points, seed, kicks done): pass a max_kicks and a generous time_limit for
  // results that do not depend on the machine.
  std::int64_t max_kicks = -1;
  // Used when max_kicks is -1 and this is > 0: the solve makes kicks_per_point * n kicks (n =
  // points.size(), duplicates included), at most kMaxKicksFromPoints, so the tour does not
  // depend on the machine's speed and time_limit is only a cap. In [0, 1e6]; 0 = no count from
  // the points.
  double kicks_per_point = 0.0;
  // The first cheap_kicks_per_point * n kicks are cheap ones (segment- and neighbour-local,
  // repaired by 3-opt and a breadth-1 LK continuation: ~20x as many per second as the later
  // kicks, which the backtracking LK step repairs). Cheap kicks win at short budgets; 0.5 per
  // point was best at 1 s on 10,000 cities and level from 10 s (docs/tsp.md). In [0, 1e6].
  double cheap_kicks_per_point = 0.5;
  // The first local search (and the seam search of the two halves, see threads) by 3-opt moves
  // with a breadth-1 Lin-Kernighan continuation instead of the backtracking LK step: about
  // 1/3 of its time, for a tour ~0.15 % longer before the kicks (camera stipples, 250,000
  // points). For tours that are only measured, with max_kicks = 0 (render() does so).
  bool quick_search = false;
  std::uint64_t seed = 1;
  // Worker threads (0 = one per core): from 50,000 cities the first local search and the kicks
  // run on two halves of the instance at once; below, a timed run (no kick count) on two
  // threads runs two chains of kicks, merged every second (docs/tsp.md). The tour of a run
  // with a kick count does not depend on it.
  int threads = 0;
  ProgressCallback progress;  // stage "tour"; returning false throws Cancelled
  void validate() const;
};

// The most kicks kicks_per_point asks for: 8-11 s of kicks on a 2-core machine at any n; at
// 287,000 cities they shorten the tour by ~0.28 %, and twice as many by only 0.08 % more
// (docs/tsp.md, "Kicks from the point count"). An explicit max_kicks is not capped.
inline constexpr std::int64_t kMaxKicksFromPoints = 150'000;

// The kicks a solve of `points` points makes unless time_limit ends it first: max_kicks, else
// kicks_per_point * points up to kMaxKicksFromPoints; -1 when only time_limit ends the kicks.
std::int64_t kick_count(const TourOptions& options, std::size_t points);

// Default options with a different time limit, kicks per point and cheap kicks per point (for
// option structs that embed TourOptions).
inline TourOptions capped_tour(double seconds, double kicks_per_point = 0.0,
                               double cheap_kicks_per_point = TourOptions{}.cheap_kicks_per_point) {
  TourOptions t;
  t.time_limit = seconds;
  t.kicks_per_point = kicks_per_point;
  t.cheap_kicks_per_point = cheap_kicks_per_point;
  return t;
}

// A closed tour: a permutation of 0..n-1 (the return to order[0] is implied), from Or-opt /
// Lin-Kernighan-style local search with kicks under Euclidean distance, and free of proper
// self-intersections (a final 2-opt pass removes any).
// n <= 3 gives 0..n-1; up to 12 distinct points are solved exactly; duplicate points are
// visited consecutively. Deterministic for (seed, number of kicks done).
std::vector<int> solve_tour(const std::vector<Point>& points, const TourOptions& options);

// solve_tour plus what the solver did.
struct TourResult {
  std::vector<int> order;
  double length = 0.0;     // under the distance that was optimised
  double seconds = 0.0;    // wall time of the whole solve
  std::int64_t kicks = 0;  // kicks performed (pass as max_kicks to reproduce the tour)
  // After construction and the first local search (from 50,000 cities: the two halves after
  // theirs, joined; docs/tsp.md).
  double initial_length = 0.0;
};
TourResult solve_tour_result(const std::vector<Point>& points, const TourOptions& options);

// Length of the closed tour `order` through `points` (Euclidean). Throws Error for an index
// outside 0..n-1.
double tour_length(const std::vector<Point>& points, const std::vector<int>& order);

// ---- TSPLIB (Reinelt 1991, "TSPLIB95") ---------------------------------------------------

// Distance functions of TSPLIB95 symmetric instances with node coordinates. All are integers:
// EUC_2D nint(euclid), CEIL_2D ceil(euclid), ATT pseudo-Euclidean, GEO geographical (km, the
// TSPLIB formula with truncated degrees), MAN_2D and MAX_2D rounded L1 / L-infinity.
enum class EdgeWeightType { euc_2d, ceil_2d, att, geo, man_2d, max_2d };

// The one table of their TSPLIB names, which the parser, the CLI and its help text use.
struct EdgeWeightInfo {
  EdgeWeightType type;
  std::string_view name;  // as in EDGE_WEIGHT_TYPE, e.g. "EUC_2D"
};
// Every type, in the order of the enum.
std::span<const EdgeWeightInfo> edge_weight_types();
std::string_view edge_weight_name(EdgeWeightType type);
std::string edge_weight_list();  // "EUC_2D, CEIL_2D, ..." for help texts and errors

struct TsplibProblem {
  std::string name;
  EdgeWeightType weight_type = EdgeWeightType::euc_2d;
  std::vector<Point> points;  // node i (0-based) is TSPLIB node i + 1
};

// Reads a TSPLIB .tsp file (TYPE TSP, NODE_COORD_SECTION). Throws Error(path, "line N: ...")
// for a malformed file: missing or bad DIMENSION, unsupported EDGE_WEIGHT_TYPE, bad numbers,
// duplicate or missing nodes, truncated sections.
TsplibProblem read_tsplib(const std::string& path);
// The same from text in memory; `source` names it in errors.
TsplibProblem parse_tsplib(std::string_view text, const std::string& source);

// Reads a TSPLIB .tour file (TOUR_SECTION, ended by -1 or EOF) as 0-based indices. Throws
// Error(path, ...) unless it is a permutation of `dimension` nodes.
std::vector<int> read_tsplib_tour(const std::string& path, std::size_t dimension);
std::vector<int> parse_tsplib_tour(std::string_view text, const std::string& source,
                                   std::size_t dimension);

// Distance between nodes i and j (0-based) under the problem's own EDGE_WEIGHT_TYPE.
std::int64_t tsplib_distance(const TsplibProblem& problem, int i, int j);
// Length of a closed tour under the problem's distance.
std::int64_t tour_length(const TsplibProblem& problem, const std::vector<int>& order);

// Solves under the problem's own distance function (same algorithm and options as solve_tour;
// no uncrossing pass, since rounded distances need not prefer uncrossed tours).
TourResult solve_tsplib(const TsplibProblem& problem, const TourOptions& options);

// A TSPLIB .tsp file of the problem's points (EUC_2D unless the problem says otherwise; the
// coordinates as given, 3 decimals), readable by parse_tsplib and other TSP solvers.
std::string format_tsplib_problem(const TsplibProblem& problem, const std::string& comment);
// Writes it atomically ("-" = stdout). Throws Error(path, ...) on failure.
void write_tsplib_problem(const std::string& path, const TsplibProblem& problem,
                          const std::string& comment);

// A TSPLIB .tour file for `order` (0-based indices written 1-based).
std::string format_tsplib_tour(const std::string& name, const std::vector<int>& order,
                               const std::string& comment);
// Writes it atomically ("-" = stdout). Throws Error(path, ...) on failure.
void write_tsplib_tour(const std::string& path, const std::string& name,
                       const std::vector<int>& order, const std::string& comment);

}  // namespace scribble
