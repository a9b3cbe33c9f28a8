// 3-opt + Lin-Kernighan local search. Its base is Or-opt (Or 1976; the "Or-3opt" of Bentley
// 1992) generalised to every sequential 3-opt move, i.e. Lin & Kernighan (1973) to depth 3 with
// full breadth: for each dirty city t1 and both tour neighbours t2, t3 ranges over the
// neighbours of t2 with positive partial gain, t4 over both tour neighbours of t3, t5 over the
// neighbours of t4, t6 over the valid tour neighbours of t5. The best closing gain is applied.
// Failing that, either a Lin-Kernighan step with tentative flips (standard and Mak & Morton
// 1993 moves, breadth at the first two levels with backtracking, depth 50 -- the scheme of
// Applegate, Bixby, Chvatal & Cook's linkern) or, cheaper, the breadth-1 extension of the best
// open two-flip state. Don't-look bits (Bentley 1992) as a queue of dirty cities. Kicks (Martin,
// Otto & Felten 1991; Applegate, Cook & Rohe 2003, "Chained Lin-Kernighan for large TSPs"):
// segment-local and neighbour-local double bridges, repaired locally from their 8 endpoints and
// rolled back (flip log) unless the tour got shorter. Long-edge moves: 2-opt and pure 3-opt
// over the longest tour edges, whose new edges need not be candidates.
#include "tsp/lin_kernighan.hpp"

#include <algorithm>
#include <limits>

namespace scribble::detail {

namespace {
constexpr int kWalkFallbackSegment = 50;
constexpr int kLkMaxDepth = 50;
}  // namespace

LinKernighan::LinKernighan(const Metric& d, const std::vector<int>& order,
                           const std::vector<int>& nbr, int k, double eps, int max_probe)
    : d_(d),
      tour_(order),
      nbr_(nbr),
      nbr_d_(nbr.size(), 0.0),
      k_(k),
      eps_(eps),
      max_probe_(max_probe),
      queued_(order.size(), 0),
      added_deg_(order.size(), 0) {
  length_ = closed_length(d, order);
  for (std::size_t i = 0; i < nbr.size(); ++i) {
    if (nbr[i] >= 0) nbr_d_[i] = d(static_cast<int>(i / static_cast<std::size_t>(k)), nbr[i]);
  }
}

void LinKernighan::push_all() {
  for (int i = 0; i < tour_.size(); ++i) push(tour_.at(i));
}

void LinKernighan::search(int t1, bool fwd, Move& best, Move& open) const {
  const int t2 = nx(fwd, t1);
  const double d12 = d_(t1, t2);
  const int* n2 = nbr_.data() + static_cast<std::size_t>(t2) * k_;
  const double* nd2 = nbr_d_.data() + static_cast<std::size_t>(t2) * k_;
  for (int i3 = 0; i3 < k_; ++i3) {
    const int t3 = n2[i3];
    if (t3 < 0) break;
    const double g1 = d12 - nd2[i3];
    if (g1 <= eps_) break;
    if (t3 == t1) continue;
    for (int side = 0; side < 2; ++side) {
      // side 0: t4 = pv(t3), a valid 2-opt; side 1: t4 = nx(t3), needs a third exchange.
      const int t4 = side == 0 ? pv(fwd, t3) : nx(fwd, t3);
      if (t4 == t2 || t4 == t1) continue;
      const double d34 = d_(t3, t4);
      if (side == 0) {
        const double g = g1 + d34 - d_(t4, t1);
        if (g > best.gain) best = Move{1, fwd, {t1, t2, t3, t4, 0, 0}, g};
      }
      const int* n4 = nbr_.data() + static_cast<std::size_t>(t4) * k_;
      const double* nd4 = nbr_d_.data() + static_cast<std::size_t>(t4) * k_;
      for (int i5 = 0; i5 < k_; ++i5) {
        const int t5 = n4[i5];
        if (t5 < 0) break;
        const double g2 = g1 + d34 - nd4[i5];
        if (g2 <= eps_) break;
        if (t5 == t1 || t5 == t3) continue;
        if (side == 0) {
          // After flipping t2..t4 the tour is t1 t4 .. t2 t3 ..; t6 is t5's new predecessor.
          const int t6 = btw(fwd, t2, t5, t4) ? nx(fwd, t5) : pv(fwd, t5);
          if (t6 == t1) continue;
          const double d56 = d_(t5, t6);
          const double g = g2 + d56 - d_(t6, t1);
          if (g > best.gain) best = Move{2, fwd, {t1, t2, t3, t4, t5, t6}, g};
          if (g2 + d56 > open.gain) open = Move{2, fwd, {t1, t2, t3, t4, t5, t6}, g2 + d56};
        } else {
          // t2..t3 closed into a cycle by (t2, t3): t5 must lie on it to break it.
          if (!btw(fwd, t2, t5, t3)) continue;
          const int t6a = nx(fwd, t5);  // segment swap, orientations kept
          const double ga = g2 + d_(t5, t6a) - d_(t6a, t1);
          if (ga > best.gain) best = Move{3, fwd, {t1, t2, t3, t4, t5, t6a}, ga};
          if (t5 != t2) {
            const int t6b = pv(fwd, t5);  // both pieces reversed
            const double gb = g2 + d_(t5, t6b) - d_(t6b, t1);
            if (gb > best.gain) best = Move{4, fwd, {t1, t2, t3, t4, t5, t6b}, gb};
          }
        }
      }
    }
  }
}

void LinKernighan::apply(const Move& m) {
  const int t2 = m.t[1], t3 = m.t[2], t4 = m.t[3], t5 = m.t[4], t6 = m.t[5];
  switch (m.type) {
    case 1:
      flip(m.fwd, t2, t4);
      break;
    case 2:
      flip(m.fwd, t2, t4);
      flip(m.fwd, t4, t6);
      break;
    case 3:  // t1 [t2..t5][t6..t3] t4 -> t1 [t6..t3][t2..t5] t4
      flip(m.fwd, t2, t3);
      flip(m.fwd, t3, t6);
      flip(m.fwd, t5, t2);
      break;
    case 4:  // t1 [t2..t6][t5..t3] t4 -> t1 [t6..t2][t3..t5] t4
      flip(m.fwd, t2, t6);
      flip(m.fwd, t5, t3);
      break;
    default:
      return;
  }
  length_ -= m.gain;
}

bool LinKernighan::improve(int t1) {
  Move best, open;
  best.gain = eps_;
  search(t1, true, best, open);
  search(t1, false, best, open);
  if (best.type == 0) {
    if (!use_lk_) return open.type != 0 && deepen(open);
    return lk(t1);
  }
  apply(best);
  const int count = best.type == 1 ? 4 : 6;
  for (int i = 0; i < count; ++i) push(best.t[i]);
  return true;
}

bool LinKernighan::deepen(const Move& open) {
  constexpr int kMaxDepth = 50;
  const bool fwd = open.fwd;
  const int t1 = open.t[0];
  chain_.clear();
  added_.clear();
  touched_.assign(open.t, open.t + 6);
  auto step = [&](int a, int b) {
    if (!fwd) std::swap(a, b);
    tour_.reverse(a, b);
    chain_.emplace_back(a, b);
  };
  auto cost = [&](int a, int b) {
    return fwd ? tour_.reverse_cost(a, b) : tour_.reverse_cost(b, a);
  };
  if (cost(open.t[1], open.t[3]) > max_probe_) return false;
  step(open.t[1], open.t[3]);
  if (cost(open.t[3], open.t[5]) > max_probe_) {
    tour_.reverse(chain_.back().second, chain_.back().first);
    return false;
  }
  step(open.t[3], open.t[5]);
  added_.emplace_back(open.t[1], open.t[2]);
  added_.emplace_back(open.t[3], open.t[4]);
  double gain = open.gain;
  double best_close = eps_;
  std::size_t best_flips = 0;
  int e = open.t[5];
  for (int depth = 3; depth < kMaxDepth; ++depth) {
    const int* row = nbr_.data() + static_cast<std::size_t>(e) * k_;
    const double* rd = nbr_d_.data() + static_cast<std::size_t>(e) * k_;
    const int ne = nx(fwd, e);
    int pick = -1, pick4 = -1;
    double pick_gain = 0.0;
    for (int i = 0; i < k_; ++i) {
      const int t = row[i];
      if (t < 0) break;
      const double g = gain - rd[i];
      if (g <= eps_) break;
      if (t == t1 || t == ne) continue;
      const int t4 = pv(fwd, t);
      bool tabu = false;
      for (const auto& [u, v] : added_) {
        if ((u == t && v == t4) || (u == t4 && v == t)) tabu = true;
      }
      if (tabu) continue;
      const double val = g + d_(t, t4);
      if (val <= pick_gain && pick >= 0) continue;
      if (cost(e, t4) > max_probe_) continue;
      if (pick < 0 || val > pick_gain) {
        pick = t;
        pick4 = t4;
        pick_gain = val;
      }
    }
    if (pick < 0) break;
    step(e, pick4);
    added_.emplace_back(e, pick);
    touched_.push_back(pick);
    touched_.push_back(pick4);
    gain = pick_gain;
    const double close = gain - d_(pick4, t1);
    if (close > best_close) {
      best_close = close;
      best_flips = chain_.size();
    }
    e = pick4;
  }
  keep_chain(best_flips, best_close);
  if (best_flips == 0) return false;
  for (int c : touched_) push(c);
  return true;
}

void LinKernighan::keep_chain(std::size_t flips, double gain) {
  while (chain_.size() > flips) {
    tour_.reverse(chain_.back().second, chain_.back().first);
    chain_.pop_back();
  }
  if (flips == 0) return;
  if (logging_) log_.insert(log_.end(), chain_.begin(), chain_.end());
  length_ -= gain;
}

void LinKernighan::clear_added() {
  for (const auto& [u, v] : lk_added_) {
    --added_deg_[u];
    --added_deg_[v];
  }
  lk_added_.clear();
}

bool LinKernighan::lk(int t1) {
  for (int dir = 0; dir < (lk_both_sides_ ? 2 : 1); ++dir) {
    lk_fwd_ = dir == 0;
    lk_base_ = t1;
    lk_e_ = nx(lk_fwd_, t1);
    chain_.clear();
    clear_added();
    touched_.assign({t1, lk_e_});
    lk_best_ = eps_;
    lk_best_flips_ = 0;
    if (!lk_step(0, d_(t1, lk_e_))) continue;
    keep_chain(lk_best_flips_, lk_best_);  // lk_best_flips_ > 0 when lk_step succeeds
    const std::size_t keep = 2 + 2 * lk_best_flips_;
    for (std::size_t i = 0; i < keep; ++i) push(touched_[i]);
    clear_added();
    return true;
  }
  clear_added();
  return false;
}

bool LinKernighan::lk_step(int level, double gain) {
  struct Cand {
    int t, s;
    bool mm;
    double g;
  };
  constexpr int kMaxCand = 64;
  Cand cand[kMaxCand];  // in collection order; taken by decreasing partial gain, ties in order
  double cg[kMaxCand];  // cand[i].g, or -inf once cand[i] has been considered
  int m = 0;
  int first = -1;  // the best candidate (first of equals)
  const bool fwd = lk_fwd_;
  const int base = lk_base_, e = lk_e_;
  auto tabu = [&](int a, int b) {
    if (added_deg_[a] == 0 || added_deg_[b] == 0) return false;
    for (const auto& [u, v] : lk_added_) {
      if ((u == a && v == b) || (u == b && v == a)) return true;
    }
    return false;
  };
  // Standard moves add (e, t) and remove (t, pv t); Mak-Morton moves add (base, t) and remove
  // (t, nx t). Candidates t come from the neighbour list of e resp. base.
  // Members in locals, and the lambda inlined: the stores to cand must not force reloads.
  const int k = k_;
  const double eps = eps_;
  const int* const nbr = nbr_.data();
  const double* const nbr_d = nbr_d_.data();
  double first_g = 0.0;  // cand[first].g
  // In kick repairs (logging_), beyond the backtracking levels, once a closing gain G* has
  // been found, a candidate must leave a partial gain above G* (linkern's rule): a descent
  // that cannot beat G* at its next close is not worth extending. Not in the first local
  // search, where it led a clustered 10^5-city instance into a worse basin.
  const double floor_g = logging_ && level >= levels_ && lk_best_flips_ > 0
                             ? lk_best_
                             : -std::numeric_limits<double>::infinity();
  auto collect = [&](int from, int skip1, int skip2, bool mm) __attribute__((always_inline)) {
    const int* row = nbr + static_cast<std::size_t>(from) * k;
    const double* rd = nbr_d + static_cast<std::size_t>(from) * k;
    for (int i = 0; i < k && m < kMaxCand; ++i) {
      const int t = row[i];
      if (t < 0) break;
      const double g1 = gain - rd[i];
      if (g1 <= eps) break;
      if (t == skip1 || t == skip2) continue;
      const int s = mm ? nx(fwd, t) : pv(fwd, t);
      const double g = g1 + d_(t, s);
      if (g <= floor_g) continue;
      cand[m] = Cand{t, s, mm, g};
      cg[m] = g;
      if (first < 0 || g > first_g) {
        first = m;
        first_g = g;
      }
      ++m;
    }
  };
  collect(e, base, nx(fwd, e), false);
  // In kick repairs the backtracking levels take standard moves only (as linkern's): with
  // Mak-Morton moves there too, a repair spends its breadth on twice the candidates. Measured
  // on 10^4-city uniform and clustered sets and TSPLIB (see docs/tsp.md); in the first local
  // search they stay (dropping them there cost 0.05 % on TSPLIB at 2 s).
  if (!logging_ || level >= levels_) collect(base, e, pv(fwd, base), true);
  const int breadth = level < levels_ ? breadth_[level] : 1;
  int tried = 0;
  for (int pick = 0; pick < m && tried < breadth; ++pick) {
    // Selection instead of sorting: usually only the first one or few are needed.
    int i = first;
    if (pick > 0) {
      // The best gain kept in a register (not reloaded through i): taken ones are -inf.
      double best = -std::numeric_limits<double>::infinity();
      for (int j = 0; j < m; ++j) {
        if (cg[j] > best) {
          best = cg[j];
          i = j;
        }
      }
    }
    cg[i] = -std::numeric_limits<double>::infinity();
    const Cand& c = cand[i];
    if (tabu(c.t, c.s)) continue;  // checked only for the candidates reached
    // Standard: reverse e..s (the free end moves to s). Mak-Morton: reverse s..base (the
    // fixed end moves to s).
    int a = c.mm ? c.s : e, b = c.mm ? base : c.s;
    if (!fwd) std::swap(a, b);
    if (tour_.reverse_cost(a, b) > max_probe_) continue;
    ++tried;
    // After the flip the path runs from ne2 around to nb.
    const int nb = c.mm ? c.s : base, ne2 = c.mm ? e : c.s;
    const double close = c.g - d_(nb, ne2);
    // A leaf (no candidate can pass the gain criterion one level down) is closed at once.
    const bool deeper =
        level + 1 < kLkMaxDepth && (c.g - nbr_d[static_cast<std::size_t>(ne2) * k] > eps ||
                                    c.g - nbr_d[static_cast<std::size_t>(nb) * k] > eps);
    if (!deeper && !(close > lk_best_)) continue;  // a leaf that does not improve: not flipped
    tour_.reverse(a, b);
    chain_.emplace_back(a, b);
    add_edge(c.mm ? base : e, c.t);
    touched_.push_back(c.t);
    touched_.push_back(c.s);
    lk_base_ = nb;
    lk_e_ = ne2;
    if (close > lk_best_) {
      lk_best_ = close;
      lk_best_flips_ = chain_.size();
    }
    if (!deeper) return true;  // the caller keeps the chain up to here
    lk_step(level + 1, c.g);
    if (lk_best_flips_ > 0) return true;
    tour_.reverse(b, a);
    chain_.pop_back();
    pop_edge();
    touched_.pop_back();
    touched_.pop_back();
    lk_base_ = base;
    lk_e_ = e;
  }
  return false;
}

bool LinKernighan::kick(Rng& rng, int max_segment) {
  const int n = tour_.size();
  const int span = std::min(max_segment, (n - 2) / 3);
  if (span < 1) return false;
  const int l1 = 1 + rng.below(span), l2 = 1 + rng.below(span), l3 = 1 + rng.below(span);
  const int p = kick_focus_.empty() ? rng.below(n) : tour_.index(random_focus_city(rng));
  auto at = [&](int i) { return tour_.at((p + i) % n); };
  return double_bridge(at(0), at(l1), at(l1 + l2), at(l1 + l2 + l3));
}

bool LinKernighan::long_edge_move(int m) {
  const int n = tour_.size();
  if (n < 8) return false;
  m = std::min(m, n);
  auto at = [&](int i) { return tour_.at(i == n ? 0 : i); };
  // Edge i runs from at(i) to at(i + 1); the m longest (ties by position), in tour order, with
  // their ends and lengths.
  std::vector<std::pair<double, int>> edges(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) edges[i] = {-d_(at(i), at(i + 1)), i};
  std::nth_element(edges.begin(), edges.begin() + (m - 1), edges.end());
  std::sort(edges.begin(), edges.begin() + m,
            [](const auto& u, const auto& v) { return u.second < v.second; });
  std::vector<int> from(static_cast<std::size_t>(m)), to(static_cast<std::size_t>(m));
  std::vector<double> len(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) {
    from[i] = at(edges[i].second);
    to[i] = at(edges[i].second + 1);
    len[i] = -edges[i].first;
  }
  // Removing edges x < y < z leaves a [a1..b] [b1..c] c1. Types: 0 the 2-opt a [b..a1] b1
  // (edges x, y); 1 a [b1..c] [a1..b] c1; 2 a [b1..c] [b..a1] c1; 3 a [c..b1] [a1..b] c1;
  // 4 a [b..a1] [c..b1] c1.
  double best = eps_;
  int type = -1, bx = 0, by = 0, bz = 0;
  for (int x = 0; x < m; ++x) {
    const int a = from[x], a1 = to[x];
    for (int y = x + 1; y < m; ++y) {
      const int b = from[y], b1 = to[y];
      const double d_xy = len[x] + len[y];
      const double d_ab = d_(a, b), d_ab1 = d_(a, b1), d_a1b1 = d_(a1, b1);
      if (d_xy - d_ab - d_a1b1 > best) {
        best = d_xy - d_ab - d_a1b1;
        type = 0;
        bx = x;
        by = y;
      }
      for (int z = y + 1; z < m; ++z) {
        const int c = from[z], c1 = to[z];
        const double removed = d_xy + len[z];
        const double added[4] = {d_ab1 + d_(c, a1) + d_(b, c1), d_ab1 + d_(c, b) + d_(a1, c1),
                                 d_(a, c) + d_a1b1 + d_(b, c1), d_ab + d_(a1, c) + d_(b1, c1)};
        for (int t = 0; t < 4; ++t) {
          if (removed - added[t] > best) {
            best = removed - added[t];
            type = 1 + t;
            bx = x;
            by = y;
            bz = z;
          }
        }
      }
    }
  }
  if (type < 0) return false;
  const int a = from[bx], a1 = to[bx], b = from[by], b1 = to[by], c = from[bz], c1 = to[bz];
  // reverse(a1, c) turns [a1..b] [b1..c] into [c..b1] [b..a1]; the others turn pieces back.
  switch (type) {
    case 0:
      tour_.reverse(a1, b);
      break;
    case 1:
      tour_.reverse(a1, c);
      tour_.reverse(c, b1);
      tour_.reverse(b, a1);
      break;
    case 2:
      tour_.reverse(a1, c);
      tour_.reverse(c, b1);
      break;
    case 3:
      tour_.reverse(a1, c);
      tour_.reverse(b, a1);
      break;
    default:
      tour_.reverse(a1, b);
      tour_.reverse(b1, c);
      break;
  }
  length_ -= best;
  for (int city : {a, a1, b, b1}) push(city);
  if (type > 0) {
    push(c);
    push(c1);
  }
  return true;
}

bool LinKernighan::walk_kick(Rng& rng, int steps) {
  const int n = tour_.size();
  if (n < 8) return false;
  int c[4];
  if (kick_focus_.empty()) {
    c[0] = rng.below(n);
    if (!kick_city_.empty()) c[0] = kick_city_[c[0]];
  } else {
    c[0] = random_focus_city(rng);
  }
  for (int i = 1; i < 4; ++i) {
    int cur = c[0];
    for (int s = 0; s < steps; ++s) {
      const int* row = nbr_.data() + static_cast<std::size_t>(cur) * k_;
      int len = 0;
      while (len < k_ && row[len] >= 0) ++len;
      if (len > 0) cur = row[rng.below(len)];
    }
    c[i] = cur;
  }
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      if (c[i] == c[j]) return false;
    }
  }
  const int base = tour_.index(c[0]);
  auto offset = [&](int x) {
    const int o = tour_.index(x) - base;
    return o < 0 ? o + n : o;
  };
  std::sort(c, c + 4, [&](int x, int y) { return offset(x) < offset(y); });
  // Segment i runs from next(c[i]) to c[i + 1]; the longest one is left in place.
  int keep = 0, keep_len = -1;
  for (int i = 0; i < 4; ++i) {
    int len = offset(c[(i + 1) % 4]) - offset(c[i]);
    if (len <= 0) len += n;
    if (len > keep_len) {
      keep_len = len;
      keep = (i + 1) % 4;
    }
  }
  // The three moved segments are reversed twice: on big instances, keep that near.
  if (n - keep_len > 4 * max_probe_) return kick(rng, kWalkFallbackSegment);
  return double_bridge(c[keep], c[(keep + 1) % 4], c[(keep + 2) % 4], c[(keep + 3) % 4]);
}

bool LinKernighan::double_bridge(int a, int b2, int c2, int d2) {
  const int b1 = tour_.next(a), c1 = tour_.next(b2), d1 = tour_.next(c2), e = tour_.next(d2);
  const double before = length_;
  const double delta = d_(a, d1) + d_(d2, c1) + d_(c2, b1) + d_(b2, e) - d_(a, b1) - d_(b2, c1) -
                       d_(c2, d1) - d_(d2, e);
  logging_ = true;
  log_.clear();
  flip(true, b1, d2);
  flip(true, d2, d1);
  flip(true, c2, c1);
  flip(true, b2, b1);
  length_ += delta;
  for (int c : {a, b1, b2, c1, c2, d1, d2, e}) push(c);
  run([](std::size_t) {});
  logging_ = false;
  const bool keep = d_.integral() ? length_ <= before : length_ < before - eps_;
  if (keep) return true;
  for (auto it = log_.rbegin(); it != log_.rend(); ++it) tour_.reverse(it->second, it->first);
  length_ = before;
  return false;
}

}  // namespace scribble::detail
