// Tour solver: permutations, degenerate inputs, optimality on small instances (brute force and
// Held-Karp written independently here), no crossings, determinism, progress and cancellation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>

#include "scribble/error.hpp"
#include "scribble/tsp.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

using test::clustered_points;
using test::proper_crossings;
using test::random_points;

bool is_permutation(const std::vector<int>& order, std::size_t n) {
  if (order.size() != n) return false;
  std::vector<char> seen(n, 0);
  for (int c : order) {
    if (c < 0 || static_cast<std::size_t>(c) >= n || seen[c]) return false;
    seen[c] = 1;
  }
  return true;
}

double brute_force(const std::vector<Point>& p) {
  std::vector<int> perm(p.size());
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    best = std::min(best, tour_length(p, perm));
  } while (std::next_permutation(perm.begin() + 1, perm.end()));
  return best;
}

double held_karp(const std::vector<Point>& p) {
  const int n = static_cast<int>(p.size());
  const int m = n - 1;
  const std::size_t full = std::size_t{1} << m;
  std::vector<double> c(full * m, std::numeric_limits<double>::infinity());
  for (int j = 0; j < m; ++j) c[(std::size_t{1} << j) * m + j] = distance(p[m], p[j]);
  for (std::size_t s = 1; s < full; ++s) {
    for (int j = 0; j < m; ++j) {
      if (!(s >> j & 1)) continue;
      for (int k = 0; k < m; ++k) {
        if (s >> k & 1) continue;
        const std::size_t t = s | (std::size_t{1} << k);
        c[t * m + k] = std::min(c[t * m + k], c[s * m + j] + distance(p[j], p[k]));
      }
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < m; ++j) best = std::min(best, c[(full - 1) * m + j] + distance(p[j], p[m]));
  return best;
}

TourOptions fixed_kicks(std::int64_t kicks, std::uint64_t seed = 1) {
  TourOptions o;
  o.max_kicks = kicks;
  o.time_limit = 1000.0;
  o.seed = seed;
  return o;
}

TEST(Tour, TrivialSizes) {
  for (int n = 0; n <= 4; ++n) {
    const auto p = random_points(n, 7);
    const auto order = solve_tour(p, TourOptions{});
    EXPECT_TRUE(is_permutation(order, p.size())) << n;
  }
}

TEST(Tour, PermutationOnRandomSets) {
  for (int n : {5, 13, 50, 500, 3000}) {
    const auto p = random_points(n, static_cast<unsigned>(n));
    const auto order = solve_tour(p, fixed_kicks(200));
    EXPECT_TRUE(is_permutation(order, p.size())) << n;
  }
}

TEST(Tour, DuplicatePointsAreVisitedTogether) {
  auto p = random_points(300, 3);
  const auto base = p;
  for (int i = 0; i < 300; ++i) p.push_back(base[static_cast<std::size_t>(i) % 37]);
  const auto order = solve_tour(p, fixed_kicks(500));
  ASSERT_TRUE(is_permutation(order, p.size()));
  const auto unique_order = solve_tour(base, fixed_kicks(500));
  // Duplicates add zero-length edges only: the tour is no longer than one through the distinct
  // points (the same run), up to round-off.
  EXPECT_NEAR(tour_length(p, order), tour_length(base, unique_order), 1e-6);

  const std::vector<Point> same(1000, Point{5.0, 5.0});
  const auto o2 = solve_tour(same, TourOptions{});
  EXPECT_TRUE(is_permutation(o2, same.size()));
  EXPECT_EQ(tour_length(same, o2), 0.0);
}

TEST(Tour, CollinearPointsGiveTheOptimalOutAndBack) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::vector<Point> p;
  for (int i = 0; i < 400; ++i) {
    const double t = u(rng);
    p.push_back({2.0 * t + 1.0, -t + 3.0});
  }
  const auto order = solve_tour(p, fixed_kicks(100));
  ASSERT_TRUE(is_permutation(order, p.size()));
  double lo = 1e300, hi = -1e300;
  for (const Point& q : p) {
    lo = std::min(lo, q.x);
    hi = std::max(hi, q.x);
  }
  const double span = (hi - lo) * std::sqrt(1.25);  // along the line
  EXPECT_NEAR(tour_length(p, order), 2.0 * span, 1e-6 * span);
}

TEST(Tour, SmallInstancesAreOptimal) {
  for (int n = 4; n <= 9; ++n) {
    const auto p = random_points(n, 100u + static_cast<unsigned>(n));
    const auto order = solve_tour(p, TourOptions{});
    ASSERT_TRUE(is_permutation(order, p.size()));
    EXPECT_NEAR(tour_length(p, order), brute_force(p), 1e-9) << n;
  }
  // Beyond the exact cut-off (12 points) the heuristic with kicks must still find the optimum.
  for (int n = 13; n <= 16; ++n) {
    for (unsigned s = 0; s < 3; ++s) {
      const auto p = random_points(n, 1000u * static_cast<unsigned>(n) + s);
      const auto order = solve_tour(p, fixed_kicks(3000));
      ASSERT_TRUE(is_permutation(order, p.size()));
      EXPECT_NEAR(tour_length(p, order), held_karp(p), 1e-9) << n << " seed " << s;
    }
  }
}

TEST(Tour, NoSelfIntersections) {
  const auto uniform = random_points(3000, 11);
  const auto o1 = solve_tour(uniform, fixed_kicks(3000));
  ASSERT_TRUE(is_permutation(o1, uniform.size()));
  EXPECT_EQ(proper_crossings(uniform, o1), 0);

  const auto clustered = clustered_points(2500, 12);
  const auto o2 = solve_tour(clustered, fixed_kicks(0));  // no kicks: local search alone
  ASSERT_TRUE(is_permutation(o2, clustered.size()));
  EXPECT_EQ(proper_crossings(clustered, o2), 0);
}

TEST(Tour, QualityOnUniformPoints) {
  // Beardwood-Halton-Hammersley: an optimal tour of n uniform points in area A is about
  // 0.7124 sqrt(n A), plus a boundary term that is a few % at n = 2000. Greedy alone is ~20%
  // above; 3-opt + LK with kicks should be within ~8% of the asymptotic value.
  const int n = 2000;
  const auto p = random_points(n, 21);
  // n / 2 cheap kicks, then LK-repaired ones.
  const TourResult r = solve_tour_result(p, fixed_kicks(5000));
  const double bhh = 0.7124 * std::sqrt(n * 1000.0 * 1000.0);
  EXPECT_LT(r.length, 1.08 * bhh);
  EXPECT_LE(r.length, r.initial_length);
  EXPECT_EQ(r.kicks, 5000);
  // The LK kicks pay off: more of them give a shorter tour, and as many cheap ones a longer one.
  const TourResult fewer = solve_tour_result(p, fixed_kicks(2 * n));
  EXPECT_LT(r.length, fewer.length);
  TourOptions all_cheap = fixed_kicks(5000);
  all_cheap.cheap_kicks_per_point = 2.5;
  EXPECT_LT(r.length, solve_tour_result(p, all_cheap).length);
}

TEST(Tour, DeterministicForSeedAndKicks) {
  const auto p = random_points(2000, 31);
  // 2000 cities: the first 1000 kicks are cheap ones, the rest LK-repaired.
  const auto a = solve_tour(p, fixed_kicks(4500, 9));
  const auto b = solve_tour(p, fixed_kicks(4500, 9));
  EXPECT_EQ(a, b);
  // A timed run on one thread is reproduced by the kick count it reports, in either kick phase
  // (4000 cheap kicks here: a release build ends 0.05 s among them, 0.25 s after them).
  for (double limit : {0.05, 0.25}) {
    TourOptions timed;
    timed.threads = 1;  // on two, two chains of kicks (see TwoChains...)
    timed.time_limit = limit;
    timed.seed = 4;
    timed.cheap_kicks_per_point = 2.0;
    const TourResult r = solve_tour_result(p, timed);
    TourOptions fixed = timed;
    fixed.max_kicks = r.kicks;
    fixed.time_limit = 1000.0;
    EXPECT_EQ(r.order, solve_tour(p, fixed)) << limit << " s, " << r.kicks << " kicks";
  }
  // 400 cities: 200 cheap kicks, 2400 one-sided LK kicks, then two-sided ones.
  const auto q = random_points(400, 32);
  EXPECT_EQ(solve_tour(q, fixed_kicks(3300, 2)), solve_tour(q, fixed_kicks(3300, 2)));
  TourOptions timed;
  timed.threads = 1;
  timed.time_limit = 0.8;  // reaches the two-sided phase in a release build
  timed.seed = 5;
  const TourResult r = solve_tour_result(q, timed);
  EXPECT_EQ(r.order, solve_tour(q, fixed_kicks(r.kicks, 5))) << r.kicks << " kicks";
}

// kicks_per_point counts the points given (duplicates too), up to kMaxKicksFromPoints, and
// yields to max_kicks (which is not capped).
TEST(Tour, KicksPerPoint) {
  auto p = random_points(300, 12);
  p.push_back(p[7]);  // a duplicate counts
  TourOptions o = fixed_kicks(-1, 3);
  o.kicks_per_point = 2.5;
  const TourResult r = solve_tour_result(p, o);
  EXPECT_EQ(r.kicks, 752);
  EXPECT_EQ(r.order, solve_tour(p, fixed_kicks(752, 3)));
  o.max_kicks = 100;
  EXPECT_EQ(solve_tour_result(p, o).kicks, 100);
  EXPECT_EQ(TourOptions().kicks_per_point, 0.0);  // scribble tsp: the time budget only
  o.max_kicks = -1;
  o.kicks_per_point = 1e6;
  o.cheap_kicks_per_point = 1e6;  // all cheap: 150,000 LK kicks would take seconds
  EXPECT_EQ(solve_tour_result(p, o).kicks, kMaxKicksFromPoints);
  o.max_kicks = kMaxKicksFromPoints + 1;
  EXPECT_EQ(solve_tour_result(p, o).kicks, kMaxKicksFromPoints + 1);
}

// The quick first search on one instance and on two halves (from 50,000 points): a valid,
// uncrossed tour that does not depend on the threads, a little longer than the full search's.
TEST(Tour, QuickSearchIsAValidTourALittleLonger) {
  for (const int n : {20000, 60000}) {
    const auto p = random_points(n, 61);
    TourOptions o = fixed_kicks(0);
    const TourResult full = solve_tour_result(p, o);
    o.quick_search = true;
    o.threads = 1;
    const TourResult one = solve_tour_result(p, o);
    o.threads = 2;
    const TourResult quick = solve_tour_result(p, o);
    ASSERT_TRUE(is_permutation(quick.order, p.size()));
    EXPECT_EQ(one.order, quick.order);
    EXPECT_EQ(proper_crossings(p, quick.order), 0);
    // Measured on uniform points: 0.41 % (20,000) and 0.28 % (60,000) longer.
    EXPECT_GT(quick.length, full.length);
    EXPECT_LT(quick.length, 1.015 * full.length);
  }
}

// Records a solve's progress reports: how many, the last fraction, and whether it never went
// back.
struct ProgressLog {
  std::vector<double> seen;  // every fraction reported, in order
  ProgressCallback callback() {
    return [this](const Progress& pr) {
      seen.push_back(pr.fraction);
      return true;
    };
  }
  int calls() const { return static_cast<int>(seen.size()); }
  double last() const { return seen.empty() ? -1.0 : seen.back(); }
  bool monotone() const {
    return std::adjacent_find(seen.begin(), seen.end(),
                              [](double a, double b) { return !(b >= a); }) == seen.end();
  }
  // Whether some report fell in [lo, hi].
  bool reported_within(double lo, double hi) const {
    return std::any_of(seen.begin(), seen.end(), [&](double f) { return f >= lo && f <= hi; });
  }
};

TEST(Tour, ProgressAndCancellation) {
  const auto p = random_points(3000, 41);
  TourOptions o = fixed_kicks(5000);
  ProgressLog reports;
  o.progress = reports.callback();
  (void)solve_tour(p, o);
  EXPECT_GT(reports.calls(), 3);
  EXPECT_TRUE(reports.monotone());
  EXPECT_DOUBLE_EQ(reports.last(), 1.0);

  int left = 6;
  o.progress = [&](const Progress&) { return --left > 0; };
  o.max_kicks = -1;
  o.time_limit = 100.0;
  EXPECT_THROW(solve_tour(p, o), Cancelled);
}

// Below 50,000 cities a timed run on two threads runs two chains of kicks, merged by a
// partition crossover every second: a permutation without crossings, well shorter than the
// first local search left it, kicks from both chains counted, progress that never goes back,
// and a cancel stops both chains.
TEST(Tour, TimedRunsOnTwoThreadsRunTwoChains) {
  const auto p = random_points(5000, 44);
  TourOptions o;
  o.threads = 2;
  o.time_limit = 2.5;  // three epochs
  o.seed = 3;
  ProgressLog reports;
  o.progress = reports.callback();
  const TourResult r = solve_tour_result(p, o);
  ASSERT_TRUE(is_permutation(r.order, p.size()));
  EXPECT_EQ(proper_crossings(p, r.order), 0);
  EXPECT_TRUE(reports.monotone());
  EXPECT_DOUBLE_EQ(reports.last(), 1.0);
  EXPECT_GT(r.kicks, 0);
  EXPECT_LT(r.length, 0.99 * r.initial_length);

  o.time_limit = 100.0;
  o.progress = [](const Progress& pr) { return pr.fraction < 0.21; };
  EXPECT_THROW(solve_tour(p, o), Cancelled);
}

// From 50,000 cities the kicks run on two halves of the instance at once, then the halves are
// joined, the cities along the cut searched again and kicked (a share of the kicks): the same
// tour for one thread and two, a permutation without crossings, every kick asked for made,
// shorter than the first local search left it, with progress that never goes back (and goes
// on while the second half runs on one thread).
TEST(Tour, LargeInstancesKickOnTwoHalvesTheSameForAnyThreadCount) {
  const int n = 60000;
  const auto p = random_points(n, 51);
  TourOptions o = fixed_kicks(n / 2, 6);
  o.threads = 1;
  ProgressLog one_thread;
  o.progress = one_thread.callback();
  const TourResult one = solve_tour_result(p, o);
  // On one thread the halves run one after the other and both report: the kicks' progress
  // (0.2..1) goes on through the second half's (0.6..0.96) without going back.
  EXPECT_TRUE(one_thread.monotone());
  EXPECT_TRUE(one_thread.reported_within(0.7, 0.9));
  o.threads = 2;
  ProgressLog reports;
  o.progress = reports.callback();
  const TourResult two = solve_tour_result(p, o);
  EXPECT_TRUE(reports.monotone());
  EXPECT_DOUBLE_EQ(reports.last(), 1.0);
  ASSERT_TRUE(is_permutation(two.order, p.size()));
  EXPECT_EQ(one.order, two.order);
  EXPECT_EQ(two.kicks, n / 2);
  EXPECT_EQ(proper_crossings(p, two.order), 0);
  EXPECT_LT(two.length, 0.997 * two.initial_length);  // measured: 0.7 % shorter
  // Beardwood-Halton-Hammersley, as above (measured: 1.3 % above it; the local search alone 2 %).
  EXPECT_LT(two.length, 1.03 * 0.7124 * std::sqrt(n * 1000.0 * 1000.0));

  // Cancelled during the halves' kicks (progress 0.2..1 over the 20 s): both stop.
  o.max_kicks = -1;
  o.time_limit = 20.0;
  o.progress = [](const Progress& pr) { return pr.fraction < 0.25; };
  EXPECT_THROW(solve_tour(p, o), Cancelled);
  o.threads = -1;
  EXPECT_THROW(solve_tour(p, o), OptionError);
}

TEST(Tour, RejectsBadInput) {
  TourOptions o;
  o.time_limit = -1.0;
  EXPECT_THROW(solve_tour(random_points(10, 1), o), Error);
  o = TourOptions{};
  o.max_kicks = -5;
  EXPECT_THROW(solve_tour(random_points(10, 1), o), Error);
  for (double bad_kpp : {-1.0, std::nan(""), 1e7}) {
    o = TourOptions{};
    o.kicks_per_point = bad_kpp;
    EXPECT_THROW(solve_tour(random_points(10, 1), o), Error) << bad_kpp;
    o = TourOptions{};
    o.cheap_kicks_per_point = bad_kpp;
    EXPECT_THROW(solve_tour(random_points(10, 1), o), Error) << bad_kpp;
  }
  std::vector<Point> bad = random_points(10, 1);
  bad[3].x = std::nan("");
  EXPECT_THROW(solve_tour(bad, TourOptions{}), Error);
}

}  // namespace
}  // namespace scribble
