// The local-search engine: sequential 3-opt moves (LK to depth 3, which include 2-opt and
// Or-opt segment moves) plus a backtracking Lin-Kernighan step (or a cheap breadth-1 LK
// continuation), over neighbour lists with don't-look bits; double-bridge kicks with local
// repair and rollback (chained Lin-Kernighan).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "tsp/array_tour.hpp"
#include "tsp/metric.hpp"

namespace scribble::detail {

// splitmix64 (Steele, Lea & Flood 2014): portable, so tours do not depend on the library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }

 private:
  std::uint64_t s_;
};

// The LK step's breadth at each of its backtracking levels (see set_search).
constexpr int kMaxLkLevels = 4;
using LkBreadth = std::array<int, kMaxLkLevels>;

// 3-opt + Lin-Kernighan local search on an array tour, with the kicks of chained LK.
class LinKernighan {
 public:
  // `nbr`: n*k neighbour lists sorted by `d`, -1 padded. `eps`: smallest gain that counts.
  // `max_probe`: longest tentative reversal (in swaps) the LK continuation may make; the array
  // costs O(n) per reversal, so large instances probe only near moves.
  LinKernighan(const Metric& d, const std::vector<int>& order, const std::vector<int>& nbr, int k,
               double eps, int max_probe);

  // Marks every city dirty (in tour order).
  void push_all();
  // Marks these cities dirty (in the order given).
  void push_cities(const std::vector<int>& cities) {
    for (int c : cities) push(c);
  }
  // Improves until no dirty city has an improving move. Calls `tick` every 4096 cities
  // examined (for progress and cancellation).
  template <class Tick>
  void run(Tick&& tick) {
    std::int64_t count = 0;
    while (!queue_.empty()) {
      const int c = queue_.front();
      queue_.pop_front();
      queued_[c] = 0;
      improve(c);
      if ((++count & 4095) == 0) tick(queue_.size());
    }
  }
  // One segment-local double-bridge kick (segments of 1..max_segment cities) followed by
  // local repair; kept if the tour got shorter (or equal, for integer distances), else rolled
  // back. Returns true when kept.
  bool kick(Rng& rng, int max_segment);
  // Double bridge through a random city t1 and three cities reached from it by random walks
  // of `steps` hops over the neighbour lists: geometrically local, but the four tour edges
  // may be far apart in the tour (the kind of kick linkern uses by default). The longest of
  // the four segments stays in place; when the others exceed 4 * max_probe cities, a segment
  // kick is made instead.
  bool walk_kick(Rng& rng, int steps);

  // Walk kicks draw their first city as a number in 0..n-1; with `city` set, that number is
  // mapped through it (the caller renumbers the cities and passes the inverse, so the kicks,
  // and hence the tours, do not depend on the numbering).
  void set_kick_cities(std::vector<int> city) { kick_city_ = std::move(city); }
  // With `cities` not empty, every kick starts at one of them, drawn uniformly (a segment
  // kick at its tour position, a walk kick at it): kicks aimed at a part of the tour, such as
  // the seam where two separately kicked halves were joined. Empty: anywhere (the default).
  void set_kick_focus(std::vector<int> cities) { kick_focus_ = std::move(cities); }
  double length() const { return length_; }
  // The best 2-opt or pure 3-opt move (segment swap, either or both segments reversed) whose
  // removed edges are among the `m` longest of the tour, made if it shortens the tour; its
  // ends are queued (run() then searches around them). The new edges need not be candidates:
  // this is how blocks far apart get reordered (drilling and clustered sets), which the
  // neighbour lists cannot see. O(n + m^3). Returns true when a move was made.
  bool long_edge_move(int m);
  // How a city without an improving 3-opt move is searched further: with `lk` the
  // backtracking Lin-Kernighan step (breadth[i] candidates at level i for the leading non-zero
  // entries, the backtracking levels; 1 beyond), else the cheap breadth-1 continuation of the
  // best open 3-opt state. With `both_sides` false the LK step starts only from t2 = next(t1)
  // (the 3-opt search before it always tries both tour neighbours): about half the cost, a
  // little weaker.
  void set_search(bool lk, LkBreadth breadth = {5, 3}, bool both_sides = true) {
    use_lk_ = lk;
    breadth_ = breadth;
    levels_ = 0;
    while (levels_ < kMaxLkLevels && breadth_[levels_] > 0) ++levels_;
    lk_both_sides_ = both_sides;
  }
  std::vector<int> order() const { return tour_.order(); }

 private:
  struct Move {
    int type = 0;  // 0 none, 1 two-opt, 2 three-opt (two flips), 3 segment swap, 4 two reversals
    bool fwd = true;
    int t[6] = {0, 0, 0, 0, 0, 0};
    double gain = 0.0;
  };

  int nx(bool fwd, int c) const { return fwd ? tour_.next(c) : tour_.prev(c); }
  int pv(bool fwd, int c) const { return fwd ? tour_.prev(c) : tour_.next(c); }
  bool btw(bool fwd, int a, int b, int c) const {
    return fwd ? tour_.between(a, b, c) : tour_.between(c, b, a);
  }
  void flip(bool fwd, int a, int b) {
    if (!fwd) std::swap(a, b);
    tour_.reverse(a, b);
    if (logging_) log_.emplace_back(a, b);
  }
  void push(int c) {
    if (!queued_[c]) {
      queued_[c] = 1;
      queue_.push_back(c);
    }
  }
  // A city of the kick focus (set_kick_focus, not empty), drawn uniformly.
  int random_focus_city(Rng& rng) const {
    return kick_focus_[rng.below(static_cast<int>(kick_focus_.size()))];
  }
  bool improve(int t1);
  // Lin-Kernighan continuation (breadth 1) from the best open two-flip state: keeps flipping
  // while the partial gain is positive, up to kMaxDepth exchanges, then keeps the best closed
  // prefix or undoes everything.
  bool deepen(const Move& open);
  // Undoes the flips of chain_ beyond the first `flips`; if any are left, logs them (during a
  // kick) and takes their closing `gain` off the length.
  void keep_chain(std::size_t flips, double gain);
  // Lin-Kernighan step from t1 (one or both tour neighbours as t2) with tentative flips: standard
  // moves (the free end moves) and Mak-Morton moves (the fixed end moves; in kick repairs only
  // beyond the backtracking levels), the candidates of a level ordered by their partial gain,
  // breadth_ of them tried at the first levels (backtracking while nothing improved), 1 beyond, up
  // to 50 flips; the first descent that closes with a gain is kept up to its best closing prefix.
  bool lk(int t1);
  bool lk_step(int level, double gain);
  // The LK step's added edges, with a count per city so most tabu checks are O(1).
  void add_edge(int a, int b) {
    lk_added_.emplace_back(a, b);
    ++added_deg_[a];
    ++added_deg_[b];
  }
  void pop_edge() {
    --added_deg_[lk_added_.back().first];
    --added_deg_[lk_added_.back().second];
    lk_added_.pop_back();
  }
  void clear_added();
  // a [b1..b2][c1..c2][d1..d2] e -> a [d1..d2][c1..c2][b1..b2] e, then repair and keep or undo.
  bool double_bridge(int a, int b2, int c2, int d2);
  void search(int t1, bool fwd, Move& best, Move& open) const;
  void apply(const Move& m);

  const Metric& d_;
  ArrayTour tour_;
  const std::vector<int>& nbr_;
  std::vector<double> nbr_d_;  // d(i, nbr[i][s]), same layout as nbr_
  int k_;
  double eps_;
  int max_probe_;
  double length_ = 0.0;
  std::deque<int> queue_;
  std::vector<char> queued_;
  std::vector<int> kick_city_;
  std::vector<int> kick_focus_;
  bool logging_ = false;
  bool use_lk_ = true;
  bool lk_both_sides_ = true;
  LkBreadth breadth_ = {5, 3};
  int levels_ = 2;  // the backtracking levels: breadth_'s leading non-zero entries
  std::vector<std::pair<int, int>> log_;
  std::vector<std::pair<int, int>> chain_;     // flips of the current deepening
  std::vector<std::pair<int, int>> added_;     // edges added by it
  std::vector<std::pair<int, int>> lk_added_;  // edges added by the LK step
  std::vector<int> added_deg_;                 // per city: its edges in lk_added_
  std::vector<int> touched_;
  // State of the LK step: the tour path runs from lk_e_ = nx(lk_base_) around to lk_base_.
  bool lk_fwd_ = true;
  int lk_base_ = 0;
  int lk_e_ = 0;
  double lk_best_ = 0.0;
  std::size_t lk_best_flips_ = 0;
};

}  // namespace scribble::detail
