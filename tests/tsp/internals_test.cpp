// Solver internals: the array tour's reversal semantics, k-d tree neighbour lists against
// brute force, the greedy construction, the uncrossing pass on tours that do cross, the
// EUC_2D rounding, the long-edge moves on blocks the neighbour lists do not connect, and kicks
// aimed at a part of the tour.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>
#include <random>

#include "support/synthetic.hpp"
#include "tsp/array_tour.hpp"
#include "tsp/construct.hpp"
#include "tsp/exact.hpp"
#include "tsp/lin_kernighan.hpp"
#include "tsp/metric.hpp"
#include "tsp/neighbors.hpp"
#include "tsp/uncross.hpp"

namespace scribble::detail {
namespace {

using test::clustered_points;
using test::proper_crossings;
using test::random_points;

// The oriented cycle as a canonical vector starting at city 0.
std::vector<int> cycle_from_zero(const ArrayTour& t) {
  std::vector<int> out;
  int c = 0;
  for (int i = 0; i < t.size(); ++i) {
    out.push_back(c);
    c = t.next(c);
  }
  return out;
}

TEST(ArrayTour, ReversalMatchesAPlainVector) {
  std::mt19937 rng(3);
  for (int n : {5, 6, 17, 64}) {
    std::vector<int> ref(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) ref[i] = i;
    ArrayTour tour(ref);
    for (int step = 0; step < 500; ++step) {
      const int a = static_cast<int>(rng() % static_cast<unsigned>(n));
      const int b = static_cast<int>(rng() % static_cast<unsigned>(n));
      // Reference: rotate so a is first, reverse up to b.
      std::vector<int> cyc = cycle_from_zero(tour);
      std::rotate(cyc.begin(), std::find(cyc.begin(), cyc.end(), a), cyc.end());
      const auto bi = std::find(cyc.begin(), cyc.end(), b);
      std::reverse(cyc.begin(), bi + 1);
      EXPECT_EQ(tour.between(a, b, tour.prev(a)), true);
      tour.reverse(a, b);
      std::rotate(cyc.begin(), std::find(cyc.begin(), cyc.end(), 0), cyc.end());
      ASSERT_EQ(cycle_from_zero(tour), cyc) << "n " << n << " step " << step;
      for (int c = 0; c < n; ++c) ASSERT_EQ(tour.prev(tour.next(c)), c);
      if (step % 7 == 0) tour.reverse(b, a);  // undo
    }
  }
}

TEST(Neighbors, KdTreeMatchesBruteForce) {
  const auto p = random_points(700, 5);
  const int k = 8;
  const auto nbr = nearest_neighbors(p, k);
  for (int i = 0; i < 700; ++i) {
    std::vector<std::pair<double, int>> all;
    for (int j = 0; j < 700; ++j) {
      if (j != i) all.emplace_back(distance(p[i], p[j]), j);
    }
    std::sort(all.begin(), all.end());
    for (int s = 0; s < k; ++s) ASSERT_EQ(nbr[static_cast<std::size_t>(i) * k + s], all[s].second);
  }
  // Quadrant lists: sorted, no self, and the nearest point of every non-empty quadrant.
  const auto quad = quadrant_neighbors(p, 10, 2);
  for (int i = 0; i < 700; ++i) {
    const int* row = quad.data() + static_cast<std::size_t>(i) * 10;
    for (int q = 0; q < 4; ++q) {
      int best = -1;
      for (int j = 0; j < 700; ++j) {
        const double dx = p[j].x - p[i].x, dy = p[j].y - p[i].y;
        const bool in = q == 0   ? (dx > 0 && dy >= 0)
                        : q == 1 ? (dx <= 0 && dy > 0)
                        : q == 2 ? (dx < 0 && dy <= 0)
                                 : (dx >= 0 && dy < 0);
        if (j != i && in && (best < 0 || distance(p[i], p[j]) < distance(p[i], p[best]))) best = j;
      }
      if (best >= 0) {
        EXPECT_NE(std::find(row, row + 10, best), row + 10) << i << " q " << q;
      }
    }
    for (int s = 1; s < 10; ++s) {
      if (row[s] < 0) break;
      EXPECT_LE(distance(p[i], p[row[s - 1]]), distance(p[i], p[row[s]]));
      EXPECT_NE(row[s], i);
    }
  }
}

TEST(Neighbors, ReverseNeighborsAreTheNearestOfThoseListingACity) {
  const auto p = clustered_points(900, 11);  // rim cities of clusters are listed from afar
  const int k = 10, extra = 2, wide = k + extra;
  const auto own = quadrant_neighbors(p, k, 2);
  const auto rows = with_reverse_neighbors(p, own, k, extra);
  ASSERT_EQ(rows.size(), p.size() * wide);
  int widened = 0;
  for (int i = 0; i < 900; ++i) {
    const int* mine = own.data() + static_cast<std::size_t>(i) * k;
    const int* row = rows.data() + static_cast<std::size_t>(i) * wide;
    // Brute force: the cities listing i that i does not list, nearest first, ties by index.
    std::vector<std::pair<double, int>> listers;
    for (int j = 0; j < 900; ++j) {
      const int* theirs = own.data() + static_cast<std::size_t>(j) * k;
      if (std::find(theirs, theirs + k, i) != theirs + k &&
          std::find(mine, mine + k, j) == mine + k) {
        listers.emplace_back(distance(p[i], p[j]), j);
      }
    }
    std::sort(listers.begin(), listers.end());
    std::vector<int> expected(mine, std::find(mine, mine + k, -1));
    for (std::size_t s = 0; s < listers.size() && s < static_cast<std::size_t>(extra); ++s) {
      expected.push_back(listers[s].second);
    }
    widened += expected.size() > static_cast<std::size_t>(k);
    std::vector<int> got(row, std::find(row, row + wide, -1));
    for (int s = static_cast<int>(got.size()); s < wide; ++s) ASSERT_EQ(row[s], -1);
    for (std::size_t s = 1; s < got.size(); ++s) {
      EXPECT_LE(distance(p[i], p[got[s - 1]]), distance(p[i], p[got[s]])) << i;
    }
    std::sort(got.begin(), got.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(got, expected) << i;
  }
  EXPECT_GT(widened, 90);  // the case is exercised, not vacuous
}

TEST(Construct, GreedyIsATourOfReasonableLength) {
  const auto p = random_points(3000, 8);
  const Metric d(MetricKind::euclid, p);
  const auto nbr = quadrant_neighbors(p, 10, 2);
  const auto order = greedy_tour(p, d, nbr, 10);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 3000; ++i) ASSERT_EQ(sorted[i], i);
  // Greedy is typically 15-20% above optimal, optimal ~0.7124 sqrt(n A) (+ boundary).
  EXPECT_LT(closed_length(d, order), 1.35 * 0.7124 * std::sqrt(3000.0) * 1000.0);
}

// The greedy heuristic over all n(n-1)/2 edges, by brute force: the reference for greedy_tour.
double full_greedy_length(const std::vector<Point>& p) {
  const int n = static_cast<int>(p.size());
  std::vector<std::pair<double, std::pair<int, int>>> edges;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) edges.push_back({distance(p[a], p[b]), {a, b}});
  }
  std::sort(edges.begin(), edges.end());
  std::vector<int> root(n), degree(n, 0);
  std::iota(root.begin(), root.end(), 0);
  const auto find = [&](int a) {
    while (root[a] != a) a = root[a] = root[root[a]];
    return a;
  };
  double length = 0.0;
  int taken = 0;
  for (const auto& [len, e] : edges) {
    const auto [a, b] = e;
    if (degree[a] == 2 || degree[b] == 2) continue;
    // The last edge closes the Hamiltonian path: its two ends are all that is left below 2.
    if (taken < n - 1 && find(a) == find(b)) continue;
    root[find(a)] = find(b);
    ++degree[a], ++degree[b];
    length += len;
    if (++taken == n) break;
  }
  return length;
}

// DIMACS-style clusters (as the challenge's portcgen): n/100 uniform centres, normal spread
// sigma = side / sqrt(n).
std::vector<Point> dimacs_clusters(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  std::normal_distribution<double> g(0.0, 1000.0 / std::sqrt(static_cast<double>(n)));
  std::vector<Point> centres(static_cast<std::size_t>(n / 100));
  for (auto& c : centres) c = {u(rng), u(rng)};
  std::vector<Point> p(static_cast<std::size_t>(n));
  for (auto& q : p) {
    const Point& c = centres[static_cast<std::size_t>(rng() % centres.size())];
    q = {c.x + g(rng), c.y + g(rng)};
  }
  return p;
}

// Quadrant candidates are long edges between clusters. A matching that took them would link
// clusters before it had joined their insides, and the greedy tour would come out longer than
// the greedy heuristic over every edge: it did, by 5-12 % (7.8 % on the mean of these seeds;
// 2-4 % now, a single run of the greedy moving by a few % with the instance at this size).
TEST(Construct, GreedyOnClustersIsAsShortAsTheFullGreedy) {
  double ratios = 0.0;
  const unsigned seeds[] = {1u, 2u, 3u};
  for (unsigned seed : seeds) {
    const auto p = dimacs_clusters(2000, seed);
    const Metric d(MetricKind::euclid, p);
    const auto order = greedy_tour(p, d, quadrant_neighbors(p, 10, 2), 10);
    ratios += closed_length(d, order) / full_greedy_length(p);
  }
  EXPECT_LT(ratios / std::size(seeds), 1.04);
}

TEST(Uncross, RemovesEveryCrossingOfAGreedyTour) {
  for (unsigned seed : {1u, 2u}) {
    const auto p = clustered_points(2500, seed);
    const Metric d(MetricKind::euclid, p);
    const auto order = greedy_tour(p, d, quadrant_neighbors(p, 10, 2), 10);
    ASSERT_GT(proper_crossings(p, order), 10);  // greedy tours do cross
    ArrayTour tour(order);
    uncross(p, tour);
    const auto fixed = tour.order();
    EXPECT_EQ(proper_crossings(p, fixed), 0);
    EXPECT_LT(closed_length(d, fixed), closed_length(d, order));
  }
}

// A random order crosses itself everywhere: long edges through many cells, and each 2-opt move
// makes edges that cross others again.
TEST(Uncross, RemovesEveryCrossingOfARandomOrder) {
  const auto p = random_points(1500, 3);
  std::vector<int> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(5);
  std::shuffle(order.begin(), order.end(), rng);
  ASSERT_GT(proper_crossings(p, order), 10000);
  ArrayTour tour(order);
  uncross(p, tour);
  const auto fixed = tour.order();
  std::vector<int> sorted = fixed;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 1500; ++i) ASSERT_EQ(sorted[i], i);
  EXPECT_EQ(proper_crossings(p, fixed), 0);
}

TEST(LinKernighan, LkSearchIsTwoOptimalAndKeepsItsLength) {
  for (const bool integral : {false, true}) {
    const auto p = clustered_points(1500, 6);
    const Metric d(integral ? MetricKind::euc_2d : MetricKind::euclid, p);
    const auto nbr = quadrant_neighbors(p, 10, 2);
    const auto start = greedy_tour(p, d, nbr, 10);
    const double eps = integral ? 0.5 : 1e-7;
    LinKernighan cheap(d, start, nbr, 10, eps, 1500);
    cheap.set_search(false);
    cheap.push_all();
    cheap.run([](std::size_t) {});
    LinKernighan lk(d, start, nbr, 10, eps, 1500);
    lk.set_search(true, {5, 3});
    lk.push_all();
    lk.run([](std::size_t) {});
    // The one-sided LK step (t2 = next(t1) only) still follows a 3-opt search of both sides.
    LinKernighan one_sided(d, start, nbr, 10, eps, 1500);
    one_sided.set_search(true, {5, 3}, false);
    one_sided.push_all();
    one_sided.run([](std::size_t) {});
    // Four backtracking levels, from the two-level step's local optimum, find more.
    LinKernighan deep(d, lk.order(), nbr, 10, eps, 1500);
    deep.set_search(true, {5, 3, 3, 2});
    deep.push_all();
    deep.run([](std::size_t) {});
    EXPECT_LT(deep.length(), lk.length() - eps);
    // The tracked length is the length of the tour, after the search and after kicks that
    // are kept or rolled back.
    EXPECT_NEAR(lk.length(), closed_length(d, lk.order()), 1e-6 * lk.length());
    EXPECT_NEAR(one_sided.length(), closed_length(d, one_sided.order()), 1e-6 * one_sided.length());
    EXPECT_NEAR(deep.length(), closed_length(d, deep.order()), 1e-6 * deep.length());
    // All are local optima: no improving 2-opt move is left that the gain criterion admits
    // (remove (a, succ a) and (c, succ c) for a candidate c of a with d(a, succ a) > d(a, c),
    // succ = next or prev).
    for (const LinKernighan* search : {&cheap, &lk, &one_sided, &deep}) {
      const std::vector<int> order = search->order();
      const int m = static_cast<int>(order.size());
      std::vector<int> next(order.size()), prev(order.size());
      for (int i = 0; i < m; ++i) {
        next[order[i]] = order[(i + 1) % m];
        prev[order[(i + 1) % m]] = order[i];
      }
      int improving = 0;
      for (const std::vector<int>* succ : {&next, &prev}) {
        for (int a = 0; a < m; ++a) {
          const int b = (*succ)[a];
          for (int s = 0; s < 10; ++s) {
            const int c = nbr[static_cast<std::size_t>(a) * 10 + s];
            if (c < 0 || c == b || (*succ)[c] == a || d(a, b) - d(a, c) <= eps) continue;
            const int e = (*succ)[c];
            if (d(a, b) + d(c, e) - d(a, c) - d(b, e) > eps) ++improving;
          }
        }
      }
      EXPECT_EQ(improving, 0);
    }
    for (LinKernighan* search : {&lk, &one_sided, &deep}) {
      Rng rng(3);
      int kept = 0;
      for (int i = 0; i < 300; ++i) {
        const double before = search->length();
        if (search->kick(rng, 100)) ++kept;
        EXPECT_LE(search->length(), before + 1e-9 * before);
      }
      EXPECT_GT(kept, 0);
      EXPECT_NEAR(search->length(), closed_length(d, search->order()), 1e-6 * search->length());
      std::vector<int> sorted = search->order();
      std::sort(sorted.begin(), sorted.end());
      for (int i = 0; i < 1500; ++i) ASSERT_EQ(sorted[i], i);
    }
  }
}

// Kicks aimed at a set of cities (the seam of the halves' join) change the tour only near
// them: focused on the left tenth of a uniform square, 3,000 cheap and LK-repaired kicks leave
// every tour edge of the right half in place, where as many unfocused kicks change many.
TEST(LinKernighan, FocusedKicksChangeTheTourOnlyNearTheFocus) {
  const int n = 4000;
  const auto p = random_points(n, 17);  // in a square of side 1000
  const Metric d(MetricKind::euclid, p);
  const auto nbr = quadrant_neighbors(p, 10, 2);
  const auto start = greedy_tour(p, d, nbr, 10);
  std::vector<int> focus;
  for (int c = 0; c < n; ++c) {
    if (p[c].x < 100.0) focus.push_back(c);
  }
  // The edges between two cities of the right half, as sorted pairs.
  auto right_edges = [&](const std::vector<int>& order) {
    std::vector<std::pair<int, int>> edges;
    for (int i = 0; i < n; ++i) {
      const int a = order[i], b = order[(i + 1) % n];
      if (p[a].x > 500.0 && p[b].x > 500.0) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
    std::sort(edges.begin(), edges.end());
    return edges;
  };
  std::vector<std::pair<int, int>> before, focused, anywhere;
  for (const bool aimed : {true, false}) {
    LinKernighan search(d, start, nbr, 10, 1e-7, n);
    search.set_search(true, {5, 3});
    search.push_all();
    search.run([](std::size_t) {});
    before = right_edges(search.order());
    if (aimed) search.set_kick_focus(focus);
    Rng rng(5);
    int kept = 0;
    for (int i = 0; i < 3000; ++i) {
      if (i == 1500) search.set_search(false);
      kept += i % 2 == 0 ? search.kick(rng, 50) : search.walk_kick(rng, 1);
    }
    EXPECT_GT(kept, 20);  // measured: 40 focused (on ~400 cities), more anywhere
    EXPECT_NEAR(search.length(), closed_length(d, search.order()), 1e-6 * search.length());
    (aimed ? focused : anywhere) = right_edges(search.order());
  }
  EXPECT_EQ(focused, before);
  std::vector<std::pair<int, int>> changed;
  std::set_difference(before.begin(), before.end(), anywhere.begin(), anywhere.end(),
                      std::back_inserter(changed));
  EXPECT_GT(changed.size(), 100u);
}

// Six blocks of 12 x 12 grid points in a row, far apart, each visited in a serpentine but the
// blocks in a scrambled order; the neighbour lists do not reach from one block to another.
TEST(LinKernighan, LongEdgeMovesReorderFarBlocks) {
  constexpr int kSide = 12, kBlocks = 6;
  constexpr double kGap = 1000.0;
  const int order_of_blocks[kBlocks] = {0, 3, 1, 5, 2, 4};
  std::vector<Point> p;
  std::vector<int> start;
  for (const int block : order_of_blocks) {
    for (int row = 0; row < kSide; ++row) {
      for (int col = 0; col < kSide; ++col) {
        const int c = row % 2 == 0 ? col : kSide - 1 - col;
        start.push_back(static_cast<int>(p.size()));
        p.push_back({block * kGap + 10.0 * c, 10.0 * row});
      }
    }
  }
  const Metric d(MetricKind::euc_2d, p);
  const auto nbr = nearest_neighbors(p, 10);  // all within the own block
  const int n = static_cast<int>(p.size());
  LinKernighan search(d, start, nbr, 10, 0.5, n);
  search.set_search(true, {5, 3});
  const double before = search.length();
  int moves = 0;
  while (moves < 100 && search.long_edge_move(50)) {
    search.run([](std::size_t) {});
    ++moves;
  }
  EXPECT_GT(moves, 0);
  EXPECT_LT(search.length(), before);
  EXPECT_NEAR(search.length(), closed_length(d, search.order()), 1e-9 * before);
  std::vector<int> sorted = search.order();
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i);
  // The tour now runs along the row of blocks and back: its edges between blocks add up to
  // about twice the row's length, not the scrambled order's detours.
  double between = 0.0;
  const std::vector<int> order = search.order();
  for (int i = 0; i < n; ++i) {
    const int a = order[i], b = order[(i + 1) % n];
    if (std::floor(p[a].x / kGap + 0.01) != std::floor(p[b].x / kGap + 0.01)) between += d(a, b);
  }
  EXPECT_LT(between, 2.0 * (kBlocks - 1) * kGap);
  // The loop ended because no move was left: no 2-opt move and no segment swap whose removed
  // edges are among the 50 longest improves (checked here by brute force over positions).
  std::vector<int> longest(static_cast<std::size_t>(n));
  std::iota(longest.begin(), longest.end(), 0);
  auto edge = [&](int i) { return d(order[i], order[(i + 1) % n]); };
  std::stable_sort(longest.begin(), longest.end(), [&](int x, int y) { return edge(x) > edge(y); });
  longest.resize(50);
  std::sort(longest.begin(), longest.end());
  int improving = 0;
  for (int x = 0; x < 50; ++x) {
    for (int y = x + 1; y < 50; ++y) {
      const int a = order[longest[x]], a1 = order[longest[x] + 1];
      const int b = order[longest[y]], b1 = order[(longest[y] + 1) % n];
      if (edge(longest[x]) + edge(longest[y]) - d(a, b) - d(a1, b1) > 0.5) ++improving;
      for (int z = y + 1; z < 50; ++z) {
        const int c = order[longest[z]], c1 = order[(longest[z] + 1) % n];
        const double removed = edge(longest[x]) + edge(longest[y]) + edge(longest[z]);
        if (removed - d(a, b1) - d(c, a1) - d(b, c1) > 0.5) ++improving;
      }
    }
  }
  EXPECT_EQ(improving, 0);
}

TEST(Metric, Euc2dRoundsToNearestLikeFloorOfHalfUp) {
  // The integer-conversion nint must agree with floor(d + 0.5) on exact halves and on
  // distances too large for the conversion.
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> coord(-1e4, 1e4);
  std::vector<Point> pts{{0, 0}, {0.5, 0}, {1.5, 0}, {2.5, 0}, {3e17, 0}, {-4e17, 1}};
  for (int i = 0; i < 200; ++i) pts.push_back({coord(gen), coord(gen)});
  const Metric d(MetricKind::euc_2d, pts);
  const int n = static_cast<int>(pts.size());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; j += 7) {
      const double dx = pts[i].x - pts[j].x, dy = pts[i].y - pts[j].y;
      EXPECT_EQ(d(i, j), std::floor(std::sqrt(dx * dx + dy * dy) + 0.5)) << i << " " << j;
    }
  }
  EXPECT_EQ(d(0, 1), 1.0);
  EXPECT_EQ(d(0, 2), 2.0);
  EXPECT_EQ(d(0, 3), 3.0);
}

TEST(Exact, HeldKarpBeatsEveryRotationOfTheIdentity) {
  const auto p = random_points(11, 4);
  const Metric d(MetricKind::euclid, p);
  const auto order = exact_tour(11, d);
  std::vector<int> id(11);
  for (int i = 0; i < 11; ++i) id[i] = i;
  EXPECT_LE(closed_length(d, order), closed_length(d, id) + 1e-9);
  std::sort(id.begin(), id.end());
  std::vector<int> s = order;
  std::sort(s.begin(), s.end());
  EXPECT_EQ(s, id);
}

}  // namespace
}  // namespace scribble::detail
