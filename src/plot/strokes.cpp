// Plot statistics and stroke optimisation: Euler trails (geometry/segments) for the fewest pen
// lifts, then a stroke order by greedy nearest free end (grid search) improved by windowed
// 2-opt on the stroke sequence (reversing a run of strokes also flips each of them).
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/segments.hpp"
#include "scribble/plot.hpp"

namespace scribble {
namespace {

Point stroke_start(const Polyline& l) { return l.points.front(); }
Point stroke_end(const Polyline& l) { return l.closed ? l.points.front() : l.points.back(); }

void reverse_stroke(Polyline& l) {
  if (l.closed) {
    std::reverse(l.points.begin() + 1, l.points.end());  // keep the start vertex
  } else {
    std::reverse(l.points.begin(), l.points.end());
  }
}

// Uniform grid over candidate entry points (both ends of open strokes, every vertex of closed
// ones), with lazy deletion of strokes already taken.
class EntryGrid {
 public:
  struct Entry {
    Point p;
    int stroke;
    int vertex;  // index in the stroke; for open strokes 0 = start, else the end
  };
  EntryGrid(std::vector<Entry> entries, double x0, double y0, double x1, double y1)
      : entries_(std::move(entries)), x0_(x0), y0_(y0) {
    const double area = std::max((x1 - x0) * (y1 - y0), 1e-12);
    const double count = static_cast<double>(std::max<std::size_t>(1, entries_.size()));
    cell_ = std::max(std::sqrt(area / count * 4.0), 1e-9);
    nx_ = std::max(1, std::min(4096, static_cast<int>((x1 - x0) / cell_) + 1));
    ny_ = std::max(1, std::min(4096, static_cast<int>((y1 - y0) / cell_) + 1));
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      cells_[cell_of(entries_[i].p)].push_back(static_cast<int>(i));
    }
  }
  // Nearest entry of a stroke not yet taken; -1 when none is left.
  int nearest(const Point& q, const std::vector<char>& taken) {
    const int cx = std::clamp(static_cast<int>((q.x - x0_) / cell_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>((q.y - y0_) / cell_), 0, ny_ - 1);
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int r = 0; r <= std::max(nx_, ny_); ++r) {
      // Cells at Chebyshev ring r are at least (r - 1) * cell away.
      if (best >= 0 && (r - 1) * cell_ > best_d) break;
      for (int y = cy - r; y <= cy + r; ++y) {
        if (y < 0 || y >= ny_) continue;
        const bool edge_row = (y == cy - r || y == cy + r);
        for (int x = cx - r; x <= cx + r; x += edge_row ? 1 : 2 * r) {
          if (x >= 0 && x < nx_)
            scan(cells_[static_cast<std::size_t>(y) * nx_ + x], q, taken, best, best_d);
          if (r == 0) break;
        }
      }
    }
    return best;
  }
  const Entry& entry(int i) const { return entries_[i]; }

 private:
  std::size_t cell_of(const Point& p) const {
    const int x = std::clamp(static_cast<int>((p.x - x0_) / cell_), 0, nx_ - 1);
    const int y = std::clamp(static_cast<int>((p.y - y0_) / cell_), 0, ny_ - 1);
    return static_cast<std::size_t>(y) * nx_ + x;
  }
  void scan(std::vector<int>& cell, const Point& q, const std::vector<char>& taken, int& best,
            double& best_d) {
    // Drop taken entries as we go (lazy deletion keeps cells short).
    std::size_t keep = 0;
    for (int i : cell) {
      if (taken[entries_[i].stroke]) continue;
      cell[keep++] = i;
      const double d = distance(q, entries_[i].p);
      if (d < best_d) best_d = d, best = i;
    }
    cell.resize(keep);
  }
  std::vector<Entry> entries_;
  std::vector<std::vector<int>> cells_;
  double x0_, y0_, cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
};

std::vector<Polyline> order_strokes(std::vector<Polyline> strokes) {
  if (strokes.size() < 2) return strokes;
  std::vector<EntryGrid::Entry> entries;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  for (std::size_t s = 0; s < strokes.size(); ++s) {
    const Polyline& l = strokes[s];
    const int n = static_cast<int>(l.points.size());
    for (int v = 0; v < n; ++v) {
      if (!l.closed && v != 0 && v != n - 1) continue;
      entries.push_back({l.points[v], static_cast<int>(s), v});
      x0 = std::min(x0, l.points[v].x), y0 = std::min(y0, l.points[v].y);
      x1 = std::max(x1, l.points[v].x), y1 = std::max(y1, l.points[v].y);
    }
  }
  EntryGrid grid(std::move(entries), x0, y0, x1, y1);
  std::vector<char> taken(strokes.size(), 0);
  std::vector<Polyline> ordered;
  ordered.reserve(strokes.size());
  Point at{0.0, 0.0};
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    const int e = grid.nearest(at, taken);
    const EntryGrid::Entry& en = grid.entry(e);
    Polyline l = std::move(strokes[en.stroke]);
    taken[en.stroke] = 1;
    if (l.closed) {
      std::rotate(l.points.begin(), l.points.begin() + en.vertex, l.points.end());
    } else if (en.vertex != 0) {
      std::reverse(l.points.begin(), l.points.end());
    }
    at = stroke_end(l);
    ordered.push_back(std::move(l));
  }
  // Windowed 2-opt: reversing strokes i+1..j swaps two pen-up moves for two others.
  const std::size_t n = ordered.size();
  const std::size_t window = 64;
  for (int pass = 0; pass < 4; ++pass) {
    bool improved = false;
    for (std::size_t i = 0; i + 2 < n; ++i) {
      const Point a = stroke_end(ordered[i]);
      const Point b = stroke_start(ordered[i + 1]);
      for (std::size_t j = i + 1; j < std::min(n - 1, i + window); ++j) {
        const Point c = stroke_end(ordered[j]);
        const Point d = stroke_start(ordered[j + 1]);
        const double gain = distance(a, b) + distance(c, d) - distance(a, c) - distance(b, d);
        if (gain > 1e-9) {
          std::reverse(ordered.begin() + static_cast<std::ptrdiff_t>(i + 1),
                       ordered.begin() + static_cast<std::ptrdiff_t>(j + 1));
          for (std::size_t k = i + 1; k <= j; ++k) reverse_stroke(ordered[k]);
          improved = true;
          break;
        }
      }
    }
    if (!improved) break;
  }
  return ordered;
}

std::size_t stroke_count(const Drawing& d) {
  std::size_t n = d.dots.size();
  for (const Polyline& l : d.lines) n += l.points.empty() ? 0 : 1;
  return n;
}

// Pen-up travel from the origin through every stroke and dot and back, as plot_stats counts it.
double travel_of(const Drawing& d) {
  Point at{0.0, 0.0};
  double travel = 0.0;
  for (const Polyline& l : d.lines) {
    if (l.points.empty()) continue;
    travel += distance(at, l.points.front());
    at = stroke_end(l);
  }
  for (const Point& p : d.dots) {
    travel += distance(at, p);
    at = p;
  }
  return travel + distance(at, Point{0.0, 0.0});
}

// Taps (pen dots: strokes that never leave their point) join no trail.
struct TapSplit {
  std::vector<Polyline> drawn, taps;
};
TapSplit split_taps(const std::vector<Polyline>& lines) {
  TapSplit out;
  for (const Polyline& l : lines) (is_tap(l) ? out.taps : out.drawn).push_back(l);
  return out;
}

}  // namespace

PlotStats plot_stats(const Drawing& d) {
  PlotStats st;
  for (const Polyline& l : d.lines) {
    if (l.points.empty()) continue;
    ++st.strokes;
    st.vertices += l.points.size();
    for (std::size_t i = 1; i < l.points.size(); ++i) {
      st.drawn_length += distance(l.points[i - 1], l.points[i]);
    }
    st.segments += l.points.size() - 1;
    if (l.closed && l.points.size() > 2) {
      st.drawn_length += distance(l.points.back(), l.points.front());
      ++st.segments;
    }
  }
  st.strokes += d.dots.size();
  st.vertices += d.dots.size();
  st.travel_length = travel_of(d);
  // A tap needs a stroke of its own.
  const TapSplit split = split_taps(d.lines);
  st.stroke_lower_bound =
      detail::build_graph(detail::segments_of(split.drawn)).trail_lower_bound() +
      split.taps.size() + d.dots.size();
  return st;
}

namespace {

Drawing optimize_drawn(const Drawing& d, const StrokeOptions& o) {
  Drawing out = d;
  if (o.order && !out.dots.empty()) {
    std::vector<Polyline> dots;
    dots.reserve(out.dots.size());
    for (const Point& p : out.dots) dots.push_back(Polyline{{p}, false});
    dots = order_strokes(std::move(dots));
    for (std::size_t i = 0; i < dots.size(); ++i) out.dots[i] = dots[i].points[0];
    if (travel_of(out) > travel_of(d)) out.dots = d.dots;
  }
  const Drawing dots_done = out;
  if (o.merge) out.lines = detail::chain_segments(detail::segments_of(d.lines));
  if (o.order) out.lines = order_strokes(std::move(out.lines));
  // Rebuilt strokes ordered from scratch can travel further than strokes that were already
  // ordered (another origin, another greedy start): then only reorder, or keep, the given ones.
  auto no_worse = [&](const Drawing& x) {
    return stroke_count(x) <= stroke_count(dots_done) && travel_of(x) <= travel_of(dots_done);
  };
  if (no_worse(out)) return out;
  if (o.order && o.merge) {
    out.lines = order_strokes(d.lines);
    if (no_worse(out)) return out;
  }
  return dots_done;
}

}  // namespace

// Taps keep their own strokes and are ordered among themselves, after the other lines.
Drawing optimize_strokes(const Drawing& d, const StrokeOptions& o) {
  TapSplit split = split_taps(d.lines);
  std::vector<Polyline>& taps = split.taps;
  if (taps.empty()) return optimize_drawn(d, o);
  Drawing drawn = d;
  drawn.lines = std::move(split.drawn);
  Drawing out = optimize_drawn(drawn, o);
  const std::size_t first_tap = out.lines.size();
  out.lines.insert(out.lines.end(), taps.begin(), taps.end());
  if (o.order) {
    Drawing ordered = out;
    ordered.lines.resize(first_tap);
    std::vector<Polyline> sorted = order_strokes(std::move(taps));
    ordered.lines.insert(ordered.lines.end(), sorted.begin(), sorted.end());
    if (travel_of(ordered) <= travel_of(out)) out = std::move(ordered);
  }
  if (stroke_count(out) > stroke_count(d) || travel_of(out) > travel_of(d)) return d;
  return out;
}

}  // namespace scribble
