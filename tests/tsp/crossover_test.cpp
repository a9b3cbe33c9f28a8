// The partition crossover: the offspring is one cycle through every city, no longer than the
// first parent, and where the parents differ in separate places it takes the shorter side of
// each (which for a double bridge means two components at once).
#include "tsp/crossover.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "support/synthetic.hpp"
#include "tsp/metric.hpp"

namespace scribble::detail {
namespace {

using test::random_points;

bool is_permutation_of_n(std::vector<int> order, int n) {
  std::sort(order.begin(), order.end());
  std::vector<int> identity(static_cast<std::size_t>(n));
  std::iota(identity.begin(), identity.end(), 0);
  return order == identity;
}

// The tour with the cities at positions [i + 1, j] reversed (a 2-opt move).
std::vector<int> reversed(std::vector<int> t, int i, int j) {
  std::reverse(t.begin() + i + 1, t.begin() + j + 1);
  return t;
}

// The tour with the three segments of lengths l1, l2, l3 after position i in reverse order:
// a [b][c][d] e -> a [d][c][b] e (a double bridge).
std::vector<int> bridged(std::vector<int> t, int i, int l1, int l2, int l3) {
  const auto b = t.begin() + i + 1;
  std::rotate(b, b + l1, b + l1 + l2 + l3);  // [c][d][b]
  std::rotate(b, b + l2, b + l2 + l3);       // [d][c][b]
  return t;
}

// A 2-opt move or a double bridge in each window [100 w, 100 w + 40) of the tour that makes it
// longer (windows where neither of a few tries does are left alone); `kind` 0 or 1 picks the
// move for even windows, the other for odd ones, and `which` which windows are changed.
std::vector<int> worsened(const std::vector<int>& t, const Metric& d, int kind, int which,
                          std::mt19937& rng) {
  std::vector<int> out = t;
  const int windows = static_cast<int>(t.size()) / 100;
  for (int w = which; w < windows; w += 2) {
    for (int attempt = 0; attempt < 10; ++attempt) {
      const int i = 100 * w + static_cast<int>(rng() % 5);
      const auto l = [&] { return 2 + static_cast<int>(rng() % 10); };
      const std::vector<int> moved =
          (w + kind) % 2 == 0 ? reversed(out, i, i + l() + 2) : bridged(out, i, l(), l(), l());
      if (closed_length(d, moved) > closed_length(d, out) + 1e-9) {
        out = moved;
        break;
      }
    }
  }
  return out;
}

TEST(PartitionCrossover, TakesTheShorterSideOfEverySeparateDifference) {
  const auto p = random_points(3000, 41);
  const Metric d(MetricKind::euclid, p);
  std::vector<int> base(p.size());
  std::iota(base.begin(), base.end(), 0);
  std::mt19937 rng(5);
  for (int kind : {0, 1}) {
    // a is base made longer in the even windows, b in the odd ones: the offspring is base.
    const std::vector<int> a = worsened(base, d, kind, 0, rng);
    const std::vector<int> b = worsened(base, d, kind, 1, rng);
    ASSERT_GT(closed_length(d, a), closed_length(d, base));
    ASSERT_GT(closed_length(d, b), closed_length(d, base));
    for (const auto& [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
      const Crossover c = partition_crossover(x, y, d);
      ASSERT_TRUE(is_permutation_of_n(c.order, 3000));
      EXPECT_NEAR(closed_length(d, c.order), closed_length(d, base), 1e-6)
          << "kind " << kind << ": not every difference was resolved";
      EXPECT_NEAR(c.gain, closed_length(d, x) - closed_length(d, c.order), 1e-6);
      EXPECT_FALSE(c.switched.empty());
    }
  }
}

TEST(PartitionCrossover, IdenticalToursGiveTheFirst) {
  const auto p = random_points(200, 42);
  const Metric d(MetricKind::euclid, p);
  std::vector<int> a(p.size());
  std::iota(a.begin(), a.end(), 0);
  std::vector<int> b = a;
  std::reverse(b.begin(), b.end());  // the same cycle, the other way round
  std::rotate(b.begin(), b.begin() + 17, b.end());
  const Crossover c = partition_crossover(a, b, d);
  EXPECT_EQ(c.order, a);
  EXPECT_EQ(c.gain, 0.0);
  EXPECT_TRUE(c.switched.empty());
}

// Unrelated tours differ almost everywhere: the offspring is still one cycle, no longer than
// the first parent, and its gain is what it saves.
TEST(PartitionCrossover, UnrelatedToursGiveOneCycleNoLongerThanTheFirst) {
  const auto p = random_points(500, 43);
  const Metric d(MetricKind::euc_2d, p);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<int> a(p.size()), b(p.size());
    std::iota(a.begin(), a.end(), 0);
    std::iota(b.begin(), b.end(), 0);
    std::shuffle(b.begin(), b.end(), rng);
    if (trial % 2 == 1) b = reversed(a, 10, 300);  // or sharing most edges
    const Crossover c = partition_crossover(a, b, d);
    ASSERT_TRUE(is_permutation_of_n(c.order, 500));
    EXPECT_LE(closed_length(d, c.order), closed_length(d, a));
    EXPECT_NEAR(c.gain, closed_length(d, a) - closed_length(d, c.order), 1e-6);
  }
}

}  // namespace
}  // namespace scribble::detail
