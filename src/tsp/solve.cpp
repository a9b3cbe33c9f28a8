// Tour solver pipeline: duplicate removal, quadrant-nearest candidate lists (k-d tree, with
// reverse neighbours below 50,000 cities), greedy edge matching, 3-opt + Lin-Kernighan local
// search (sequential 3-opt + backtracking LK step) with don't-look bits, then chained local
// search (Martin, Otto & Felten 1991; Applegate, Cook & Rohe 2003): cheap double-bridge kicks
// (n / 2 by default; alternately segment-local and neighbour-local, repaired by 3-opt + a
// breadth-1 LK continuation), then segment kicks repaired by the full LK step (one-sided for the
// first 6n), until the time budget or the kick count runs out (a timed run on two threads runs
// two such chains, merged by a partition crossover every second); a final pass removes any
// crossing.
//
// Up to 12 distinct points are solved exactly (Held-Karp). See docs/tsp.md.
//
// Layout: solve() validates, merges duplicates and picks the solver; the heuristic one,
// chained_lin_kernighan(), is its named steps (candidate_lists, greedy_tour,
// first_local_search, kick_schedule or two_chains), so another solver can be added beside it.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

#include "core/parallel.hpp"
#include "scribble/error.hpp"
#include "scribble/tsp.hpp"
#include "tsp/construct.hpp"
#include "tsp/crossover.hpp"
#include "tsp/exact.hpp"
#include "tsp/lin_kernighan.hpp"
#include "tsp/metric.hpp"
#include "tsp/neighbors.hpp"
#include "tsp/uncross.hpp"

namespace scribble {

namespace {

using detail::Metric;
using detail::MetricKind;

constexpr int kNeighbors = 10;   // candidate list length
constexpr int kPerQuadrant = 2;  // of which up to 2 nearest per quadrant
// Plus up to 2 of the cities that list a city but are not in its row (below kSplitCities;
// see candidate_lists).
constexpr int kReverseNeighbors = 2;
// From this many cities the first local search and the kicks run on two halves at once (see
// "Two halves at once" below).
constexpr int kSplitCities = 50000;
constexpr int kKickSegment = 50;  // cheap segment kicks: three segments of 1..50 cities
constexpr int kWalkSteps = 1;     // walk kicks: three random neighbours of a random city
// LK breadth at the backtracking levels: first local search, kick repair, and kick repair
// from kDeepKicksPerCity * n kicks on. The deeper repair makes ~30 % fewer kicks per second;
// once a chain has made 5 kicks per city its tour gains more from each kick's depth than
// from their number (3-15k cities at 10 s, 3 seeds: fnl4461 -0.04 %, pcb3038 -0.03 %,
// brd14051 -0.03 %, six others within +-0.02 %; see docs/tsp.md). From the first LK kick on
// it cost up to 0.05 % at 10 s (tried 2026-12-24).
constexpr detail::LkBreadth kInitBreadth = {3, 1};
constexpr detail::LkBreadth kKickBreadth = {5, 3};
constexpr detail::LkBreadth kDeepKickBreadth = {5, 3, 3, 2};
constexpr int kDeepKicksPerCity = 5;
// Of the LK kicks, the first 6 per city repair with a one-sided LK step (t2 = next(t1) only):
// ~1.4x the kicks per second, which wins until the tour stagnates; then both sides.
constexpr int kOneSidedKicksPerCity = 6;
// LK-repaired segment kicks: segments of 1..L cities, L = 2e4 / sqrt(n) clamped to 50..400
// (400 at ~2.5k cities, ~170 at 13.5k; tuned on the TSPLIB set of docs/tsp.md).
constexpr double kLkSegmentScale = 2e4;
constexpr double kLkSegmentMin = 50.0;
constexpr double kLkSegmentMax = 400.0;
// Tentative LK reversals are limited to kProbeFactor * sqrt(n) swaps (no limit up to ~2,500
// cities, where a reversal's shorter side, at most n / 2, is always within it).
constexpr double kProbeFactor = 25.0;
// Long-edge moves (LinKernighan::long_edge_move) among the 50 longest tour edges (at most a
// quarter of them): after the first local search while they shorten the tour (at most 100),
// then once every n kicks (at least 1,000: small instances kick fast). On drilling-like
// blocks of rows they reorder the blocks, which no kick did (P10000 x 4 at 2 s: -2.0 %; see
// docs/tsp.md).
constexpr int kLongEdges = 50;
constexpr int kLongEdgeRounds = 100;
constexpr std::int64_t kLongEdgeMinKicks = 1000;
// After the halves are joined, kicks that start at the seam's cities (those with a candidate
// across the cut), which the halves' kicks never reached: this share of the kick phase's time
// (from the split to the time limit) in a timed run; in a run of K kicks, the share of K that
// one thread makes in that time while two make the rest at the same rate (K / 39). On 10^5
// cities at 10-30 s, uniform -0.06 %, clustered -0.06 %, drilling-like -0.26 % (docs/tsp.md).
constexpr double kSeamShare = 0.05;
// Below kSplitCities a timed run on two threads runs two chains of kicks at once, merged by
// a partition crossover after every epoch of this many seconds (see "Two chains at once").
constexpr double kChainEpoch = 1.0;
// What follows the kicks (the halves' join and seam search, the uncrossing) is not timed; the
// kicks stop this share of the construction's measured time early to leave room for it (both
// are O(n): 0.5-1 s after 6-9 s of construction at 10^6 cities on the 2-core reference machine).
constexpr double kTailShare = 0.2;
// The tour's progress fractions: construction reports up to 0.1, the first local search
// 0.1..kKickProgress, the kicks kKickProgress..1.
constexpr double kKickProgress = 0.2;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Indices of the distinct points (first occurrence) and, for each, its duplicates.
struct Distinct {
  std::vector<int> first;
  std::vector<std::vector<int>> extra;  // only for points that have duplicates
  std::vector<int> extra_of;            // index into `extra` per distinct point, or -1
};

Distinct distinct_points(const std::vector<Point>& points) {
  std::vector<int> idx(points.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    const Point &p = points[a], &q = points[b];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    return a < b;
  });
  std::vector<int> rep(points.size(), -1);
  for (std::size_t i = 0; i < idx.size(); ++i) {
    rep[idx[i]] = (i > 0 && points[idx[i]] == points[idx[i - 1]]) ? rep[idx[i - 1]] : idx[i];
  }
  Distinct out;
  std::vector<int> slot(points.size(), -1);
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (rep[i] == i) {
      slot[i] = static_cast<int>(out.first.size());
      out.first.push_back(i);
      out.extra_of.push_back(-1);
    } else {
      const int s = slot[rep[i]];
      if (out.extra_of[s] < 0) {
        out.extra_of[s] = static_cast<int>(out.extra.size());
        out.extra.emplace_back();
      }
      out.extra[out.extra_of[s]].push_back(i);
    }
  }
  return out;
}

// Sorts each neighbour row by the metric (the k-d tree sorts by Euclidean distance).
void sort_rows(std::vector<int>& nbr, int k, const Metric& d) {
  const int n = static_cast<int>(nbr.size() / static_cast<std::size_t>(k));
  for (int i = 0; i < n; ++i) {
    int* row = nbr.data() + static_cast<std::size_t>(i) * k;
    const int len = static_cast<int>(std::find(row, row + k, -1) - row);
    std::stable_sort(row, row + len, [&](int a, int b) { return d(i, a) < d(i, b); });
  }
}

// ---- The steps of the chained Lin-Kernighan solver -------------------------------------

// Step 1, candidates: neighbour lists, n rows of k cities sorted by the metric (-1 padded).
struct Candidates {
  std::vector<int> nbr;
  int k = 0;
};

// The quadrant neighbours of every city, widened by `reverse` of the cities that list it.
// The reverse entries pay on clusters, where a rim city listed by another cluster's cities
// then reaches them back: on four generated 10^4-city DIMACS-clustered instances (3 seeds
// each) -0.17 % at 10 s and -0.29 % at 1 s; the uniform, stipple and TSPLIB means moved
// by less than 0.02 %.
// In the two-halves regime they measured worse (C100000, three instances: +0.15 % at 10 s),
// so solve() asks for them only below kSplitCities (see docs/tsp.md).
Candidates candidate_lists(const std::vector<Point>& points, const Metric& d, int threads = 1,
                           int reverse = 0) {
  const int n = static_cast<int>(points.size());
  Candidates c;
  c.k = std::min(kNeighbors, n - 1);
  c.nbr = detail::quadrant_neighbors(points, c.k, std::min(kPerQuadrant, c.k / 4),
                                     detail::thread_count(threads));
  if (reverse > 0 && c.k > 0) {
    c.nbr = detail::with_reverse_neighbors(points, c.nbr, c.k, reverse);
    c.k += reverse;
  }
  if (d.kind() != MetricKind::euclid) sort_rows(c.nbr, c.k, d);
  return c;
}

// The smallest gain that counts as an improvement: half a unit for integer distances, else a
// tiny fraction of the instance's extent.
double smallest_gain(const std::vector<Point>& points, const Metric& d) {
  double extent = 0.0;
  for (const Point& p : points) {
    extent = std::max({extent, std::fabs(p.x - points[0].x), std::fabs(p.y - points[0].y)});
  }
  return d.integral() ? 0.5 : 1e-10 * extent;
}

// The longest tentative reversal of the LK step on n cities (see kProbeFactor).
int probe_limit(int n) {
  return static_cast<int>(
      std::min(static_cast<double>(n), kProbeFactor * std::sqrt(static_cast<double>(n))));
}

// The cities renumbered in tour order: city i of the renumbered instance is label[i].
struct Renumbering {
  std::vector<int> label;    // new -> old
  std::vector<int> inverse;  // old -> new
  std::vector<Point> points;
};

// Renumbers the cities in `order` (city i becomes order[i]) and rewrites the candidate rows
// to match: tour neighbours then have nearby numbers, so reversals, position look-ups,
// coordinates and neighbour rows touch nearby memory (a few per cent faster at 10^4 cities).
Renumbering renumber(const std::vector<Point>& points, const std::vector<int>& order,
                     Candidates& candidates) {
  const int n = static_cast<int>(points.size());
  const int k = candidates.k;
  Renumbering r;
  r.label = order;
  r.inverse.resize(static_cast<std::size_t>(n));
  r.points.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) r.inverse[r.label[i]] = i;
  std::vector<int> nbr2(candidates.nbr.size());
  for (int i = 0; i < n; ++i) {
    r.points[i] = points[r.label[i]];
    const int* row = candidates.nbr.data() + static_cast<std::size_t>(r.label[i]) * k;
    int* out = nbr2.data() + static_cast<std::size_t>(i) * k;
    for (int s = 0; s < k; ++s) out[s] = row[s] < 0 ? -1 : r.inverse[row[s]];
  }
  candidates.nbr.swap(nbr2);
  return r;
}

// The LK step with breadth kInitBreadth (or, with options.quick_search, the cheap breadth-1
// continuation) from the queued cities until none has an improving move; tick(queued) is
// called as the queue drains.
template <class Tick>
void search_queued(detail::LinKernighan& search, const TourOptions& options, Tick&& tick) {
  search.set_search(!options.quick_search, kInitBreadth);
  search.run(tick);
}

// Long-edge moves while they shorten the tour, each followed by the current search around
// its ends.
void relink_long_edges(detail::LinKernighan& search, int n) {
  const int m = std::clamp(n / 4, 3, kLongEdges);
  for (int round = 0; round < kLongEdgeRounds && search.long_edge_move(m); ++round) {
    search.run([](std::size_t) {});
  }
}

// Step 3, first local search: every city queued, search_queued, then relink_long_edges.
// Reports progress 0.1..kKickProgress; throws Cancelled once `stop` (if given) is set; returns the
// tour length.
double first_local_search(detail::LinKernighan& search, int n, const TourOptions& options,
                          const std::atomic<bool>* stop = nullptr) {
  search.push_all();
  double shown = 0.1;  // the queue can grow again: keep the reported fraction monotone
  search_queued(search, options, [&](std::size_t queued) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) throw Cancelled();
    const double done = 1.0 - static_cast<double>(queued) / n;
    shown = std::max(shown, 0.1 + (kKickProgress - 0.1) * std::clamp(done, 0.0, 1.0));
    report_progress(options.progress, "tour", shown);
  });
  relink_long_edges(search, n);
  return search.length();
}

// Where a run of the kick schedule starts and stops.
struct KickRun {
  std::int64_t first_kick = 0;  // the schedule's number of its first kick
  std::int64_t max_kicks = -1;  // kicks to make; < 0: until the time limit
  std::chrono::steady_clock::time_point start;
  double limit = 0.0;  // stop once this many seconds have passed since start
  // Progress is the time since start over this (at least limit), or the share of the kicks
  // made, whichever is further.
  double progress_limit = 0.0;
  const std::atomic<bool>* stop = nullptr;  // stop once set
};

// Step 4, the kick schedule: first options.cheap_kicks_per_point * n kicks of the cheap kind
// (alternately segment-local and neighbour-local, repaired by 3-opt + the breadth-1
// continuation) -- tens of thousands per second, the best use of short budgets -- then segment
// kicks repaired by the backtracking LK step, ~20x dearer each but far more effective once the
// cheap ones stagnate; the first kOneSidedKicksPerCity * n of those with the cheaper one-sided
// step; from kick kDeepKicksPerCity * n on with four backtracking levels; relink_long_edges once
// every max(n, kLongEdgeMinKicks) kicks. The schedule starts at kick number run.first_kick (the
// seam kicks continue the halves', a chain its last epoch); reports progress kKickProgress..1.
// Returns the kicks made.
std::int64_t kick_schedule(detail::LinKernighan& search, int n, const TourOptions& options,
                           const KickRun& run) {
  const std::int64_t first_kick = run.first_kick;
  const double shown_limit = std::max(run.limit, run.progress_limit);
  const auto cheap_kicks = static_cast<std::int64_t>(options.cheap_kicks_per_point * n);
  const std::int64_t one_sided_kicks = kOneSidedKicksPerCity * static_cast<std::int64_t>(n);
  const std::int64_t deep_kicks = kDeepKicksPerCity * static_cast<std::int64_t>(n);
  const int lk_segment = static_cast<int>(std::clamp(
      kLkSegmentScale / std::sqrt(static_cast<double>(n)), kLkSegmentMin, kLkSegmentMax));
  const auto set_phase = [&](std::int64_t kick) {
    if (kick < cheap_kicks) {
      search.set_search(false);
    } else {
      const bool both_sides = kick >= cheap_kicks + one_sided_kicks;
      search.set_search(true, kick >= deep_kicks ? kDeepKickBreadth : kKickBreadth, both_sides);
    }
  };
  set_phase(first_kick);

  const std::int64_t relink_every = std::max<std::int64_t>(n, kLongEdgeMinKicks);
  const std::int64_t end = run.max_kicks < 0 ? -1 : first_kick + run.max_kicks;
  detail::Rng rng(options.seed);
  std::int64_t kicks = first_kick;
  while (end < 0 || kicks < end) {
    const double elapsed = seconds_since(run.start);
    if (elapsed >= run.limit) break;
    if (((kicks - first_kick) & 255) == 0) {
      if (run.stop != nullptr && run.stop->load(std::memory_order_relaxed)) break;
      double f = shown_limit > 0.0 ? elapsed / shown_limit : 1.0;
      if (end > 0) f = std::max(f, static_cast<double>(kicks) / static_cast<double>(end));
      report_progress(options.progress, "tour",
                      kKickProgress + (1.0 - kKickProgress) * std::min(f, 1.0));
    }
    if (kicks > first_kick && kicks % relink_every == 0) relink_long_edges(search, n);
    if (kicks == cheap_kicks || kicks == cheap_kicks + one_sided_kicks || kicks == deep_kicks) {
      set_phase(kicks);
    }
    if (kicks < cheap_kicks) {
      // Alternate the two kinds: segment kicks refine along the tour, walk kicks reconnect
      // tour-distant parts that are close in the plane.
      if (kicks % 2 == 1) {
        search.walk_kick(rng, kWalkSteps);
      } else {
        search.kick(rng, kKickSegment);
      }
    } else {
      search.kick(rng, lk_segment);
    }
    ++kicks;
  }
  return kicks - first_kick;
}

// ---- Two chains at once ------------------------------------------------------------------
// Below kSplitCities, in a timed run on two threads, the kicks run as two chains (Martin, Otto
// & Felten's chained local search, twice) from the same tour, one thread each, seeds of their
// own. After each epoch of kChainEpoch seconds the partition crossover of their tours (the
// shorter one first) takes each part where they differ from the tour that is shorter there,
// the offspring is searched again around the cities where it took the other's edges, and both
// chains go on from it; their kicks continue the schedule where each left it. Most kept kicks
// of the two chains change separate parts of the tour, so the offspring keeps most of both
// (from ~60 % of their sum in the first second to nearly all later, 10^4 cities). A counted run
// keeps one chain, so its tour stays the same on any thread count.

std::vector<int> two_chains(std::vector<int> tour, const Metric& d, const Candidates& candidates,
                            double eps, const std::vector<int>& kick_cities,
                            const TourOptions& options, std::chrono::steady_clock::time_point start,
                            double limit, std::int64_t& kicks) {
  const int n = static_cast<int>(tour.size());
  std::int64_t made[2] = {0, 0};
  std::atomic<bool> stop{false};
  for (std::uint64_t epoch = 0; seconds_since(start) < limit; ++epoch) {
    const double epoch_end = std::min(limit, seconds_since(start) + kChainEpoch);
    std::vector<int> tours[2];
    double lengths[2] = {0.0, 0.0};
    detail::parallel_tasks(2, 2, stop, [&](int c) {
      detail::LinKernighan chain(d, tour, candidates.nbr, candidates.k, eps, probe_limit(n));
      chain.set_kick_cities(kick_cities);
      TourOptions o = options;
      o.seed = options.seed + 0x9E3779B97F4A7C15ull * (c + 1) + 0xD1B54A32D192ED03ull * epoch;
      if (c != 0) o.progress = {};  // one thread reports (callbacks need not be thread-safe)
      made[c] += kick_schedule(chain, n, o, {made[c], -1, start, epoch_end, limit, &stop});
      tours[c] = chain.order();
      lengths[c] = chain.length();
    });
    const int first = lengths[1] < lengths[0] ? 1 : 0;
    detail::Crossover child = detail::partition_crossover(tours[first], tours[1 - first], d);
    if (child.switched.empty()) {
      tour = std::move(tours[first]);
      continue;
    }
    detail::LinKernighan search(d, child.order, candidates.nbr, candidates.k, eps, probe_limit(n));
    search.push_cities(child.switched);
    search_queued(search, options, [](std::size_t) {});
    tour = search.order();
  }
  kicks = made[0] + made[1];
  return tour;
}

// ---- Two halves at once ------------------------------------------------------------------
// From kSplitCities cities the first local search and the kicks run on two halves of the
// instance, one thread each: the cities split at the median x (ties by y, then number), each
// half's cities taken in the order of the greedy tour and solved as a tour of their own (the
// first local search, which also mends the cut, then the half's share of the kicks, a seed
// each); the two cycles are then joined by the
// cheapest exchange of one edge each among candidate pairs across the cut, and the cities with
// a candidate across it are searched again; last, kSeamShare of the kicks start at those
// cities (the seam's). The tour does not depend on the thread count.

struct Half {
  std::vector<int> cities;    // in tour order (the caller's numbering)
  std::vector<int> searched;  // the half's tour after its first local search (if kicked)
  std::vector<int> order;     // the half's tour after its kicks, the caller's numbering
  std::int64_t kicks = 0;
};

void solve_half(Half& half, const std::vector<Point>& points, MetricKind kind, double eps,
                const TourOptions& options, std::int64_t max_kicks,
                std::chrono::steady_clock::time_point start, double limit,
                const std::atomic<bool>& stop) {
  const int m = static_cast<int>(half.cities.size());
  std::vector<Point> sub(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) sub[i] = points[half.cities[i]];
  const Metric d(kind, sub);
  const Candidates c = candidate_lists(sub, d);
  std::vector<int> identity(static_cast<std::size_t>(m));
  std::iota(identity.begin(), identity.end(), 0);
  detail::LinKernighan search(d, identity, c.nbr, c.k, eps, probe_limit(m));
  first_local_search(search, m, options, &stop);
  const auto in_caller_numbers = [&](std::vector<int> order) {
    for (int& city : order) city = half.cities[city];
    return order;
  };
  if (max_kicks != 0) half.searched = in_caller_numbers(search.order());
  half.kicks = kick_schedule(search, m, options, {0, max_kicks, start, limit, limit, &stop});
  half.order = in_caller_numbers(search.order());
}

// The two halves' cycles as one tour, joined where one edge of each is exchanged for two
// across the cut at the least cost (candidate pairs only).
std::vector<int> join_halves(const Half& a, const Half& b, const Metric& d,
                             const Candidates& candidates, const std::vector<std::uint8_t>& side) {
  std::vector<int> pos(side.size());
  for (const Half* h : {&a, &b}) {
    for (std::size_t i = 0; i < h->order.size(); ++i) pos[h->order[i]] = static_cast<int>(i);
  }
  auto step = [&](const Half& h, int c, int dir) {
    const int m = static_cast<int>(h.order.size());
    return h.order[(pos[c] + dir + m) % m];
  };
  // Exchange (x, x') of a and (y, y') of b for (x, y) and (x', y').
  int x = a.order[0], xd = 1, y = b.order[0], yd = 1;
  double best = INFINITY;
  for (int c : a.order) {
    const int* row = candidates.nbr.data() + static_cast<std::size_t>(c) * candidates.k;
    for (int s = 0; s < candidates.k; ++s) {
      const int e = row[s];
      if (e < 0 || side[e] != 1) continue;
      for (int cd : {1, -1}) {
        for (int ed : {1, -1}) {
          const int c2 = step(a, c, cd), e2 = step(b, e, ed);
          const double delta = d(c, e) + d(c2, e2) - d(c, c2) - d(e, e2);
          if (delta < best) best = delta, x = c, xd = cd, y = e, yd = ed;
        }
      }
    }
  }
  // x' ... x (all of a, away from x), then y ... y' (all of b, away from y'); y' -> x' closes.
  std::vector<int> order;
  order.reserve(a.order.size() + b.order.size());
  int c = step(a, x, xd);
  for (std::size_t i = 0; i < a.order.size(); ++i, c = step(a, c, xd)) order.push_back(c);
  c = y;
  for (std::size_t i = 0; i < b.order.size(); ++i, c = step(b, c, -yd)) order.push_back(c);
  return order;
}

// The first local search and the kick phase on two halves (see above), from the greedy tour
// `order`; returns the joined, re-searched tour and sets `kicks` and `initial_length` (the
// halves after their first local search, joined).
std::vector<int> split_search(const std::vector<int>& order, const std::vector<Point>& points,
                              const Metric& d, const Candidates& candidates, double eps,
                              const TourOptions& options, std::int64_t max_kicks,
                              std::chrono::steady_clock::time_point start, double limit,
                              std::int64_t& kicks, double& initial_length) {
  const int n = static_cast<int>(order.size());
  std::vector<int> by_x(static_cast<std::size_t>(n));
  std::iota(by_x.begin(), by_x.end(), 0);
  std::nth_element(by_x.begin(), by_x.begin() + n / 2, by_x.end(), [&](int i, int j) {
    const Point &p = points[i], &q = points[j];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    return i < j;
  });
  std::vector<std::uint8_t> side(static_cast<std::size_t>(n), 1);
  for (int i = 0; i < n / 2; ++i) side[by_x[i]] = 0;
  Half halves[2];
  for (int c : order) halves[side[c]].cities.push_back(c);
  // A counted run gives K / 39 of its K kicks to the seam (see kSeamShare) and the rest to the
  // halves by their sizes; a timed one the time from halves_limit on.
  std::int64_t seam_kicks = -1;
  std::int64_t budgets[2] = {-1, -1};
  if (max_kicks >= 0) {
    seam_kicks = std::llround(static_cast<double>(max_kicks) * kSeamShare / (2.0 - kSeamShare));
    const std::int64_t halves_kicks = max_kicks - seam_kicks;
    budgets[0] = halves_kicks * static_cast<std::int64_t>(halves[0].cities.size()) / n;
    budgets[1] = halves_kicks - budgets[0];
  }
  const double split_at = seconds_since(start);
  const double halves_limit = split_at + (limit - split_at) * (1.0 - kSeamShare);
  const int threads = detail::thread_count(options.threads, 2);
  // On one thread the halves run one after the other, so each gets its share of the time.
  const double half_limits[2] = {
      threads > 1
          ? halves_limit
          : split_at + (halves_limit - split_at) * static_cast<double>(halves[0].cities.size()) / n,
      halves_limit};
  std::atomic<bool> stop{false};
  double shown = 0.0;  // the fraction reported so far
  detail::parallel_tasks(2, threads, stop, [&](int h) {
    TourOptions o = options;
    o.seed = options.seed + 0x9E3779B97F4A7C15ull * (h + 1);
    if (h != 0 && threads > 1) {
      o.progress = {};  // one thread reports (callbacks need not be thread-safe)
    } else if (options.progress) {
      o.progress = [&, h](const Progress& p) {
        Progress q = p;
        if (q.fraction > kKickProgress) {
          // On one thread a counted half's share of its own kicks is its part of the halves'
          // (a timed half's share of the time is the whole run's already); the halves' kicks
          // end at 1 - kSeamShare of the kick phase, the seam's take the rest.
          double u = (q.fraction - kKickProgress) / (1.0 - kKickProgress);
          if (threads == 1 && max_kicks >= 0) {
            const auto b0 = static_cast<double>(budgets[0]), b1 = static_cast<double>(budgets[1]);
            u = (h == 0 ? u * b0 : b0 + u * b1) / std::max(1.0, b0 + b1);
          }
          q.fraction = kKickProgress + (1.0 - kKickProgress) * u * (1.0 - kSeamShare);
        }
        // The second half's first local search would report less again.
        shown = std::max(shown, q.fraction);
        q.fraction = shown;
        return options.progress(q);
      };
    }
    solve_half(halves[h], points, d.kind(), eps, o, budgets[h], start, half_limits[h], stop);
  });
  kicks = halves[0].kicks + halves[1].kicks;
  std::vector<int> seam;
  for (int c = 0; c < n; ++c) {
    const int* row = candidates.nbr.data() + static_cast<std::size_t>(c) * candidates.k;
    for (int s = 0; s < candidates.k; ++s) {
      if (row[s] >= 0 && side[row[s]] != side[c]) {
        seam.push_back(c);
        break;
      }
    }
  }
  detail::LinKernighan joined(d, join_halves(halves[0], halves[1], d, candidates, side),
                              candidates.nbr, candidates.k, eps, probe_limit(n));
  joined.push_cities(seam);
  search_queued(joined, options, [](std::size_t) {});
  if (max_kicks != 0 && !seam.empty()) {
    TourOptions o = options;
    o.seed = options.seed + 0x9E3779B97F4A7C15ull * 3;
    joined.set_kick_focus(std::move(seam));
    kicks += kick_schedule(joined, n, o, {kicks, seam_kicks, start, limit, limit, nullptr});
  }
  if (max_kicks == 0) {
    initial_length = joined.length();
  } else {
    for (Half& h : halves) h.order.swap(h.searched);
    initial_length =
        detail::closed_length(d, join_halves(halves[0], halves[1], d, candidates, side));
  }
  return joined.order();
}

// The heuristic solver, for more than kExactMaxCities distinct points: candidates ->
// greedy construction (step 2) -> first local search -> kick schedule, on the cities
// renumbered in greedy-tour order (mapped back at the end), then the uncrossing pass
// (Euclidean only), with at most `max_kicks` kicks (< 0: no limit). Sets result.initial_length
// and result.kicks; returns the city order.
std::vector<int> chained_lin_kernighan(const std::vector<Point>& points, const Metric& d,
                                       const TourOptions& options, std::int64_t max_kicks,
                                       std::chrono::steady_clock::time_point start,
                                       TourResult& result) {
  const int n = static_cast<int>(points.size());
  Candidates candidates =
      candidate_lists(points, d, options.threads, n < kSplitCities ? kReverseNeighbors : 0);
  report_progress(options.progress, "tour", 0.05);
  const std::vector<int> greedy = detail::greedy_tour(points, d, candidates.nbr, candidates.k);
  report_progress(options.progress, "tour", 0.1);
  const double limit = options.time_limit - kTailShare * seconds_since(start);

  Renumbering r = renumber(points, greedy, candidates);
  const Metric dl(d.kind(), r.points);
  std::vector<int> identity(static_cast<std::size_t>(n));  // the greedy tour, renumbered
  std::iota(identity.begin(), identity.end(), 0);
  const double eps = smallest_gain(points, d);
  std::vector<int> order;
  if (n >= kSplitCities) {
    order = split_search(identity, r.points, dl, candidates, eps, options, max_kicks, start, limit,
                         result.kicks, result.initial_length);
  } else {
    detail::LinKernighan search(dl, identity, candidates.nbr, candidates.k, eps, probe_limit(n));
    // Kicks draw their cities in the original numbering, so tours do not depend on it.
    search.set_kick_cities(r.inverse);
    result.initial_length = first_local_search(search, n, options);
    if (max_kicks < 0 && detail::thread_count(options.threads, 2) > 1) {
      order = two_chains(search.order(), dl, candidates, eps, r.inverse, options, start, limit,
                         result.kicks);
    } else {
      result.kicks =
          kick_schedule(search, n, options, {0, max_kicks, start, limit, limit, nullptr});
      order = search.order();
    }
  }
  for (int& c : order) c = r.label[c];
  if (d.kind() == MetricKind::euclid) {
    detail::ArrayTour tour(order);
    detail::uncross(points, tour);
    order = tour.order();
  }
  return order;
}

// ---- The solver --------------------------------------------------------------------------

// Validates, merges duplicate points, solves the distinct ones (exactly up to
// kExactMaxCities, else by chained_lin_kernighan) and visits each duplicate after its first.
TourResult solve(const std::vector<Point>& all, MetricKind kind, const TourOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  for (const Point& p : all) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw Error("tour", "point coordinates must be finite");
    }
  }
  TourResult result;
  const Distinct distinct = distinct_points(all);
  std::vector<Point> points;
  points.reserve(distinct.first.size());
  for (int i : distinct.first) points.push_back(all[i]);
  const int n = static_cast<int>(points.size());
  const Metric d(kind, points);
  report_progress(options.progress, "tour", 0.0);

  std::vector<int> order;
  if (n <= detail::kExactMaxCities) {
    order = detail::exact_tour(n, d);
    result.initial_length = detail::closed_length(d, order);
  } else {
    order =
        chained_lin_kernighan(points, d, options, kick_count(options, all.size()), start, result);
  }

  result.order.reserve(all.size());
  for (int u : order) {
    result.order.push_back(distinct.first[u]);
    if (distinct.extra_of[u] >= 0) {
      for (int dup : distinct.extra[distinct.extra_of[u]]) result.order.push_back(dup);
    }
  }
  result.length = detail::closed_length(Metric(kind, all), result.order);
  result.seconds = seconds_since(start);
  report_progress(options.progress, "tour", 1.0);
  return result;
}

}  // namespace

std::int64_t kick_count(const TourOptions& options, std::size_t points) {
  if (options.max_kicks >= 0 || !(options.kicks_per_point > 0.0)) return options.max_kicks;
  const double kicks = options.kicks_per_point * static_cast<double>(points);
  return static_cast<std::int64_t>(std::min(kicks, static_cast<double>(kMaxKicksFromPoints)));
}

TourResult solve_tour_result(const std::vector<Point>& points, const TourOptions& options) {
  return solve(points, MetricKind::euclid, options);
}

std::vector<int> solve_tour(const std::vector<Point>& points, const TourOptions& options) {
  return solve(points, MetricKind::euclid, options).order;
}

TourResult solve_tsplib(const TsplibProblem& problem, const TourOptions& options) {
  return solve(problem.points, detail::metric_kind(problem.weight_type), options);
}

double tour_length(const std::vector<Point>& points, const std::vector<int>& order) {
  for (int c : order) {
    if (c < 0 || static_cast<std::size_t>(c) >= points.size()) {
      throw Error("tour", "point index out of range");
    }
  }
  return detail::closed_length(detail::Metric(MetricKind::euclid, points), order);
}

}  // namespace scribble
