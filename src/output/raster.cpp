// Coverage rasteriser on Cairo's A8 surfaces, region by region. Everything that can reach a
// region is one Cairo path stroked at once, so Cairo computes the union of the stroke there:
// overlapping lines count once, as ink on paper does.
//
// Why regions (issue 14): stroking the whole drawing as one path made Cairo hold every outline
// edge at once (a 5M-vertex walk: 3.9 GB, a crash under a 3 GB address-space cap, and 4 % of
// its ink lost) and sweep every edge of a self-crossing drawing on every sample row (15 min).
// With round caps and joins a polyline's stroke is exactly the union of its segments'
// capsules, so a region strokes only the runs of consecutive segments that come within half a
// pen of it, each segment clipped to the region grown by half a pen: nothing changes inside,
// and region corners are whole output pixels. (Cairo's anti-aliasing itself depends a little
// on what else is in the path, up to 1/15 of a sample at an edge: that is the only difference.)
//  - The frame is cut into tiles of RasterOptions::tile samples; a region reached by more than
//    kMaxPieces segments and dots is cut in four, recursively, down to kMinRegion samples, so
//    a Cairo call holds at most kMaxPieces pieces (a few MB). A smallest region still over
//    that is drawn in calls composited with OVER, which differs from the union where edges of
//    two calls share a sample (thousands of segments crossing 4 x 4 pixels; such regions are
//    nearly always solid ink after the first call, which ends them).
//  - Cairo's cost is the sample rows each outline edge spans, more where edges cross. A region
//    whose pieces carry its area in ink many times over is first drawn from an even sample of
//    them: when that is solid, so is the union, and the rest is skipped (long lines crossing
//    the frame over and over cost a few calls per tile).
//  - The work is predicted for every tile before anything is drawn, and a drawing predicted
//    over RasterOptions::max_work fails at once with Error("raster", ...); while drawing,
//    kRunSlack times the budget is the hard limit.
//  - Cairo 1.16 crashes (longjmp to a stale jmp_buf) when malloc fails inside its scan
//    converter, so before the first band of tiles and every heavy one kHeadroom bytes, far more
//    than a call needs, and room for the band's lists are reserved and released: when they
//    cannot be had, Error instead of a crash.
#include "scribble/raster.hpp"

#include <cairo.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include "core/parallel.hpp"
#include "output/raster_geometry.hpp"
#include "scribble/error.hpp"

namespace scribble {

double Coverage::total() const {
  double sum = 0.0;
  for (float v : ink) sum += v;
  return sum;
}

namespace {

using detail::clip_parameters;
using detail::lerp;
using detail::Region;
using detail::Segments;

constexpr double kMargin = 2.0;           // samples of slack around a region (selecting, clipping)
constexpr double kMaxPen = 1e6;           // widest pen or dot, samples (Cairo's 24.8 fixed point)
constexpr double kCallEdges = 1 << 17;    // outline edges per Cairo call, about, at most
constexpr std::size_t kMaxPieces = 1024;  // pieces per Cairo call, at most
constexpr int kMinRegion = 16;            // samples; regions are not cut below this
constexpr double kCrossRows = 4.0;        // weight of the rows of a piece crossing its region
constexpr double kProbeOdds = 8.0;        // probe only a region likely to come out solid
constexpr double kRunSlack = 2.0;         // drawing may charge this times the budget
constexpr std::size_t kHeadroom = std::size_t{64} << 20;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Outline edges Cairo makes for one piece: two sides and about a circle of arcs (tolerance
// 0.1 sample: 2 pi / sqrt(2 * 0.1 / r) segments).
double edges_per_piece(double r) { return 4.0 + 2.0 * std::numbers::pi * std::sqrt(5.0 * r); }

// Pieces per Cairo call for a pen of radius r.
std::size_t call_size(double r) {
  return std::clamp<std::size_t>(static_cast<std::size_t>(kCallEdges / edges_per_piece(r)), 16,
                                 kMaxPieces);
}

void check(cairo_status_t status) {
  if (status == CAIRO_STATUS_NO_MEMORY) throw Error("raster", "out of memory in Cairo");
  if (status != CAIRO_STATUS_SUCCESS) throw Error("raster", cairo_status_to_string(status));
}

// Cairo's scan converter crashes when malloc fails: make sure there is room for its calls
// (a few MB each) and `more` bytes of our own.
void ensure_headroom(std::size_t more) {
  void* p = std::malloc(kHeadroom + more);
  if (!p) throw Error("raster", "out of memory (no room left for Cairo)");
  std::free(p);
}

// An A8 surface over a region, drawing in region-local sample coordinates.
class Surface {
 public:
  explicit Surface(const Region& region)
      : region_(region),
        surface_(cairo_image_surface_create(CAIRO_FORMAT_A8, region.w, region.h),
                 cairo_surface_destroy),
        cr_(nullptr, cairo_destroy) {
    check(cairo_surface_status(surface_.get()));
    cr_.reset(cairo_create(surface_.get()));
    check(cairo_status(cr_.get()));
    cairo_set_source_rgba(cr_.get(), 0, 0, 0, 1);
    cairo_set_line_cap(cr_.get(), CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr_.get(), CAIRO_LINE_JOIN_ROUND);
    cairo_set_fill_rule(cr_.get(), CAIRO_FILL_RULE_WINDING);
  }
  cairo_t* cr() const { return cr_.get(); }
  Point local(const Point& p) const { return {p.x - region_.x0, p.y - region_.y0}; }
  // Strokes or fills the path built so far.
  void paint(bool fill) {
    if (fill) {
      cairo_fill(cr_.get());
    } else {
      cairo_stroke(cr_.get());
    }
    check(cairo_status(cr_.get()));
    cairo_surface_flush(surface_.get());
  }
  // Every sample fully inked.
  bool solid() const {
    const unsigned char* data = cairo_image_surface_get_data(surface_.get());
    const int stride = cairo_image_surface_get_stride(surface_.get());
    for (int y = 0; y < region_.h; ++y) {
      const unsigned char* row = data + static_cast<std::ptrdiff_t>(y) * stride;
      if (!std::all_of(row, row + region_.w, [](unsigned char v) { return v == 255; })) {
        return false;
      }
    }
    return true;
  }
  // Adds the coverage, box-filtered s x s, to `out`.
  void accumulate(Coverage& out, int s) const {
    const unsigned char* data = cairo_image_surface_get_data(surface_.get());
    const int stride = cairo_image_surface_get_stride(surface_.get());
    const float norm = 1.0f / (255.0f * static_cast<float>(s * s));
    for (int y = 0; y < region_.h / s; ++y) {
      float* dst =
          &out.ink[static_cast<std::size_t>(region_.y0 / s + y) * out.width + region_.x0 / s];
      for (int sy = 0; sy < s; ++sy) {
        const unsigned char* src = data + static_cast<std::ptrdiff_t>(y * s + sy) * stride;
        for (int x = 0; x < region_.w / s; ++x) {
          int sum = 0;
          for (int sx = 0; sx < s; ++sx) sum += src[x * s + sx];
          dst[x] += static_cast<float>(sum) * norm;
        }
      }
    }
  }

 private:
  Region region_;
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface_;
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr_;
};

using Items = std::vector<std::uint32_t>;

// Draws the segments and dots that reach a tile, cutting it while they are too many.
class Renderer {
 public:
  // `work` is charged by every renderer of one raster (one per thread), up to `budget`.
  Renderer(const Segments& segs, const std::vector<Point>& dots, double k, double line_r,
           double dot_r, int s, double budget, std::atomic<double>& work, Coverage& out)
      : segs_(segs),
        dots_(dots),
        k_(k),
        line_r_(line_r),
        dot_r_(dot_r),
        s_(s),
        budget_(budget),
        work_(work),
        out_(out),
        line_call_(call_size(line_r)),
        dot_call_(call_size(dot_r)) {}

  std::pair<Point, Point> segment(std::uint32_t g) {
    line_ = segs_.line_of(g, line_);
    return segs_.get(line_, g);
  }
  std::pair<Point, Point> dot(std::uint32_t i) const {
    const Point p{dots_[i].x * k_, dots_[i].y * k_};
    return {p, p};
  }

  // The work drawing the tile `region` is expected to charge, from its pieces' extents, the
  // leaf size their number implies, and whether their ink will make the tile solid.
  double predict(const Region& region, const Items& lines, const Items& dots) {
    const Items mine_l =
        select(region, lines, line_r_, [&](std::uint32_t g) { return segment(g); });
    const Items mine_d = select(region, dots, dot_r_, [&](std::uint32_t i) { return dot(i); });
    const double n = static_cast<double>(mine_l.size() + mine_d.size());
    if (n == 0.0) return 0.0;
    const double side = std::max(region.w, region.h);
    const double calls = static_cast<double>(std::min(line_call_, dot_call_));
    // Regions are cut until they hold at most a call's worth, so leaves hold about half that.
    const double leaf = std::clamp(side * std::sqrt(calls / (2.0 * n)), 1.0 * kMinRegion, side);
    const double e = line_r_ + kMargin, setup = edges_per_piece(line_r_);
    const Rect box = region.grown(e);
    double work = 0.0, ink = 0.0, t0, t1;
    for (std::uint32_t g : mine_l) {
      const auto [a, b] = segment(g);
      if (!clip_parameters(a, b, box, t0, t1)) continue;
      const Point p = lerp(a, b, t0), q = lerp(a, b, t1);
      const double lx = std::abs(q.x - p.x), ly = std::abs(q.y - p.y);
      const double rows = std::min(ly + 2.0 * line_r_, 1.0 * region.h);
      const double pieces = 1.0 + (lx + ly + 2.0 * e) / leaf;
      work += rows * (std::max(lx, ly) > leaf ? kCrossRows : 1.0) + setup * pieces;
      ink += 2.0 * line_r_ * std::hypot(lx, ly);
    }
    const double dot_work = std::min(2.0 * dot_r_, 1.0 * region.h) + edges_per_piece(dot_r_);
    work += static_cast<double>(mine_d.size()) * dot_work;
    ink += static_cast<double>(mine_d.size()) * std::numbers::pi * dot_r_ * dot_r_;
    const double area = static_cast<double>(region.w) * region.h;
    const double need = (std::log(area) + kProbeOdds) * area;
    if (ink >= 2.0 * need) work *= std::min(1.0, 3.0 * need / ink);
    return work;
  }

  // Draws the region; `lines` and `dots` hold (at least) everything that reaches it,
  // ascending.
  void render(const Region& region, const Items& lines, const Items& dots) {
    Items mine_l = select(region, lines, line_r_, [&](std::uint32_t g) { return segment(g); });
    Items mine_d = select(region, dots, dot_r_, [&](std::uint32_t i) { return dot(i); });
    if (mine_l.empty() && mine_d.empty()) return;
    const bool few = mine_l.size() <= line_call_ && mine_d.size() <= dot_call_;
    // Halves on whole output pixels, for sides over kMinRegion samples and 1 pixel.
    const int w0 = region.w > kMinRegion && region.w >= 2 * s_ ? s_ * (region.w / s_ / 2) : 0;
    const int h0 = region.h > kMinRegion && region.h >= 2 * s_ ? s_ * (region.h / s_ / 2) : 0;
    const bool can_cut = w0 > 0 || h0 > 0;
    if (!few && can_cut && probe(region, mine_l, mine_d)) return;
    if (few || !can_cut) {
      Surface surface(region);
      if (!draw_lines(surface, region, mine_l, 1)) draw_dots(surface, region, mine_d, 1);
      surface.accumulate(out_, s_);
      return;
    }
    const int wa = w0 > 0 ? w0 : region.w, ha = h0 > 0 ? h0 : region.h;
    for (const Region& part :
         {Region{region.x0, region.y0, wa, ha},
          Region{region.x0 + wa, region.y0, region.w - wa, ha},
          Region{region.x0, region.y0 + ha, wa, region.h - ha},
          Region{region.x0 + wa, region.y0 + ha, region.w - wa, region.h - ha}}) {
      if (part.w > 0 && part.h > 0) render(part, mine_l, mine_d);
    }
  }

  // The items among `from` that come within r + kMargin of `region`.
  template <typename Get>
  Items select(const Region& region, const Items& from, double r, Get&& get) const {
    Items out;
    if (from.empty()) return out;
    const Rect box = region.grown(r + kMargin);
    double t0, t1;
    for (std::uint32_t i : from) {
      const auto [a, b] = get(i);
      const auto [x0, x1] = std::minmax(a.x, b.x);
      const auto [y0, y1] = std::minmax(a.y, b.y);
      if (x1 < box.x0 || x0 > box.x1 || y1 < box.y0 || y0 > box.y1) continue;
      const bool inside = x0 >= box.x0 && x1 <= box.x1 && y0 >= box.y0 && y1 <= box.y1;
      if (inside || clip_parameters(a, b, box, t0, t1)) out.push_back(i);
    }
    return out;
  }

  // When an even sample of the pieces carries enough ink to cover the region many times over,
  // draws it: if that is solid, so is the union. True when the region is done.
  bool probe(const Region& region, const Items& lines, const Items& dots) {
    // Were pieces thrown at random, a sample would be missed by all of them with probability
    // exp(-ink / area): ask for fewer than exp(-kProbeOdds) holes expected.
    const double area = static_cast<double>(region.w) * region.h;
    const double need = (std::log(area) + kProbeOdds) * area;
    const double most = 2.0 * line_r_ * (std::hypot(region.w, region.h) + 2.0 * line_r_);
    const double calls = static_cast<double>(std::min(line_call_, dot_call_));
    if (calls * std::max(most, std::numbers::pi * dot_r_ * dot_r_) < need) return false;
    // The lines' ink, estimated from an even sample of at most 256 of them.
    const Rect box = region.grown(0.0);
    double ink = 0.0, t0, t1;
    const std::size_t every = lines.size() / 256 + 1;
    for (std::size_t k = 0; k < lines.size(); k += every) {
      const auto [a, b] = segment(lines[k]);
      if (clip_parameters(a, b, box, t0, t1)) ink += 2.0 * line_r_ * (t1 - t0) * distance(a, b);
    }
    ink *=
        static_cast<double>(lines.size()) / static_cast<double>((lines.size() + every - 1) / every);
    ink += static_cast<double>(dots.size()) * std::numbers::pi * dot_r_ * dot_r_;
    // An even sample carrying 1.5 times what is needed, if one call can hold it.
    const double pieces = static_cast<double>(lines.size() + dots.size());
    const double wanted = 1.5 * need / (ink / pieces);
    if (!(wanted <= calls)) return false;
    const std::size_t step = static_cast<std::size_t>(std::max(1.0, pieces / wanted));
    Surface surface(region);
    if (!draw_lines(surface, region, lines, step)) draw_dots(surface, region, dots, step);
    if (!surface.solid()) return false;
    surface.accumulate(out_, s_);
    return true;
  }

  void charge(double work) {
    if (work_.fetch_add(work, std::memory_order_relaxed) + work > budget_) {
      throw Error("raster", "the drawing is too heavy to rasterise: over " + num(budget_) +
                                " units of work (long lines crossing over and over; fewer " +
                                "or shorter lines, a wider pen, or a smaller target)");
    }
  }

  // Strokes lines[0], lines[step], ... as runs of consecutive segments (a run breaks where a
  // segment is missing or clipped), in calls of at most line_call_ pieces; true when the
  // surface is solid after a call that left more to draw (the rest is skipped).
  bool draw_lines(Surface& surface, const Region& region, const Items& lines, std::size_t step) {
    if (lines.empty()) return false;
    cairo_t* c = surface.cr();
    cairo_set_line_width(c, 2.0 * line_r_);
    const Rect box = region.grown(line_r_ + kMargin);
    const double setup = edges_per_piece(line_r_);
    std::size_t in_call = 0, open = 0;
    bool has_open = false;  // the path ends at the unclipped end of segment `open`
    double work = 0.0;
    for (std::size_t k = 0; k < lines.size(); k += step) {
      const std::uint32_t g = lines[k];
      const auto [a, b] = segment(g);
      double t0, t1;
      if (!clip_parameters(a, b, box, t0, t1)) continue;
      const Point p = surface.local(lerp(a, b, t0)), q = surface.local(lerp(a, b, t1));
      if (!(has_open && in_call > 0 && g == open + 1 && g != segs_.first(line_) && t0 == 0.0)) {
        cairo_move_to(c, p.x, p.y);
      }
      cairo_line_to(c, q.x, q.y);
      has_open = t1 == 1.0;
      open = g;
      const double top = std::clamp(std::min(p.y, q.y) - line_r_, 0.0, 1.0 * region.h);
      const double bottom = std::clamp(std::max(p.y, q.y) + line_r_, 0.0, 1.0 * region.h);
      work += (bottom - top) * (t0 > 0.0 && t1 < 1.0 ? kCrossRows : 1.0) + setup;
      if (++in_call == line_call_ && k + step < lines.size()) {
        charge(work);
        surface.paint(false);
        in_call = 0;
        work = 0.0;
        if (surface.solid()) return true;
      }
    }
    if (in_call > 0) {
      charge(work);
      surface.paint(false);
    }
    return false;
  }

  // Fills dots[0], dots[step], ... in calls of at most dot_call_.
  void draw_dots(Surface& surface, const Region& region, const Items& dots, std::size_t step) {
    if (dots.empty()) return;
    cairo_t* c = surface.cr();
    const Rect box = region.grown(dot_r_ + kMargin);
    const double cost = std::min(2.0 * dot_r_, 1.0 * region.h) + edges_per_piece(dot_r_);
    std::size_t in_call = 0;
    for (std::size_t k = 0; k < dots.size(); k += step) {
      const Point p = dot(dots[k]).first;
      if (p.x < box.x0 || p.x > box.x1 || p.y < box.y0 || p.y > box.y1) continue;
      const Point q = surface.local(p);
      cairo_new_sub_path(c);
      cairo_arc(c, q.x, q.y, dot_r_, 0.0, 2.0 * std::numbers::pi);
      if (++in_call == dot_call_ && k + step < dots.size()) {
        charge(cost * static_cast<double>(in_call));
        surface.paint(true);
        in_call = 0;
        if (surface.solid()) return;
      }
    }
    if (in_call > 0) {
      charge(cost * static_cast<double>(in_call));
      surface.paint(true);
    }
  }

  const Segments& segs_;
  const std::vector<Point>& dots_;
  double k_, line_r_, dot_r_;
  int s_;
  double budget_;
  std::atomic<double>& work_;
  Coverage& out_;
  std::size_t line_call_, dot_call_;
  std::size_t line_ = 0;  // line of the last segment looked up
};

// Pen radius in samples, 0 when nothing is drawn.
double radius(double diameter, double k, bool any, const char* what) {
  if (!any || !(diameter > 0.0)) return 0.0;
  const double r = diameter * k / 2.0;
  if (!std::isfinite(r) || 2.0 * r > kMaxPen) {
    throw Error("raster", std::string(what) + " of " + num(2.0 * r) +
                              " samples is too wide (at most " + num(kMaxPen) + ")");
  }
  return r;
}

// The items i (f(i, a, b) per item) that come within e samples of band [y0, y1) of the
// frame; each a->b must have finite differences.
template <typename ForEach>
void select_band(ForEach&& for_each, double e, double width, double y0, double y1, Items& out) {
  out.clear();
  const Rect slab{-e, y0 - e, width + e, y1 + e};
  for_each([&](std::size_t i, const Point& a, const Point& b) {
    double t0, t1;
    if (clip_parameters(a, b, slab, t0, t1)) out.push_back(static_cast<std::uint32_t>(i));
  });
}

Coverage rasterize_regions(const Drawing& drawing, const RasterOptions& options) {
  const double scale = options.scale;
  const double w = options.width > 0 ? options.width : std::ceil(drawing.width * scale - 1e-9);
  const double h = options.height > 0 ? options.height : std::ceil(drawing.height * scale - 1e-9);
  if (!(w <= 32767) || !(h <= 1e7) || !(w * h <= 1e9)) {
    char why[160];
    std::snprintf(why, sizeof why,
                  "a raster of %.0fx%.0f pixels is too large (at most 32767 wide and 1e9 "
                  "pixels; lower the resolution)",
                  w, h);
    throw Error("raster", why);
  }
  if (!(options.max_work >= 0.0)) throw Error("raster", "the work budget must be >= 0");
  Coverage out;
  out.width = std::max(1, static_cast<int>(w));
  out.height = std::max(1, static_cast<int>(h));
  // At most 32767 samples a row (as when a band of pixels had to be one Cairo surface) and
  // 2^30 a column.
  const int s = std::clamp(options.supersample, 1,
                           std::max(1, std::min(32767 / out.width, (1 << 30) / out.height)));
  const int width = out.width * s, height = out.height * s;
  const int tile = s * std::max(1, std::min(options.tile, 1 << 20) / s);
  out.ink.assign(static_cast<std::size_t>(out.width) * out.height, 0.0f);

  const double k = scale * s;  // samples per drawing unit
  const double line_r = radius(drawing.line_width, k, !drawing.lines.empty(), "line width");
  const double dot_r = radius(drawing.dot_diameter, k, !drawing.dots.empty(), "dot diameter");
  const Segments segs(drawing, k);
  if (segs.size() > std::numeric_limits<std::uint32_t>::max() ||
      drawing.dots.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw Error("raster", "more than 2^32 segments or dots");
  }
  const auto each_segment = [&](auto&& f) {
    segs.for_each([&](std::size_t g, const Point& a, const Point& b) {
      if (!std::isfinite(b.x - a.x) || !std::isfinite(b.y - a.y)) {
        throw Error("raster", "the drawing has a non-finite or huge coordinate");
      }
      f(g, a, b);
    });
  };
  const auto each_dot = [&](auto&& f) {
    for (std::size_t i = 0; i < drawing.dots.size(); ++i) {
      const Point p{drawing.dots[i].x * k, drawing.dots[i].y * k};
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
        throw Error("raster", "the drawing has a non-finite or huge coordinate");
      }
      f(i, p, p);
    }
  };

  // Bands of tiles are drawn on all threads at once (rows of `out` are a band's own), each
  // thread with its own Renderer, taking the next band as it finishes one. Nothing a tile
  // writes depends on the thread that drew it.
  const int bands = (height + tile - 1) / tile;
  const int threads = detail::thread_count(options.threads, static_cast<std::size_t>(bands));
  // Calls f(renderer, band, region, band_lines, band_dots) for every tile, each band on one
  // thread; with `report`, progress is reported (and cancels) on the calling thread.
  const auto each_tile = [&](double budget, bool report, auto&& f) {
    std::atomic<double> work{0.0};
    std::atomic<int> next{0}, done{0};
    std::atomic<bool> failed{false};
    detail::parallel_chunks(threads, threads, [&](int thread, std::size_t, std::size_t) {
      Renderer renderer(segs, drawing.dots, k, line_r, dot_r, s, budget, work, out);
      Items band_lines, band_dots;
      try {
        for (int band = next++; band < bands && !failed; band = next++) {
          const int y0 = band * tile, rows = std::min(tile, height - y0);
          if (line_r > 0.0) {
            select_band(each_segment, line_r + kMargin, width, y0, y0 + rows, band_lines);
          }
          if (dot_r > 0.0) {
            select_band(each_dot, dot_r + kMargin, width, y0, y0 + rows, band_dots);
          }
          for (int x0 = 0; x0 < width; x0 += tile) {
            f(renderer, band, Region{x0, y0, std::min(tile, width - x0), rows}, band_lines,
              band_dots);
          }
          ++done;
          if (report && thread == 0) {
            report_progress(options.progress, "raster",
                            static_cast<double>(done) / static_cast<double>(bands));
          }
        }
      } catch (...) {
        failed = true;  // the other threads stop at their next band
        throw;
      }
    });
  };
  // The prediction, summed per band and then in band order (the same for any thread count).
  std::vector<double> band_work(static_cast<std::size_t>(bands), 0.0);
  each_tile(INFINITY, false,
            [&](Renderer& renderer, int band, const Region& region, const Items& lines,
                const Items& dots) {
              band_work[static_cast<std::size_t>(band)] += renderer.predict(region, lines, dots);
            });
  double predicted = 0.0;
  for (const double b : band_work) predicted += b;
  if (predicted > options.max_work) {
    throw Error("raster", "the drawing is too heavy to rasterise: about " + num(predicted) +
                              " units of work, over the budget of " + num(options.max_work) +
                              " (long lines crossing over and over; fewer or shorter lines, a " +
                              "wider pen, or a smaller target)");
  }
  report_progress(options.progress, "raster", 0.0);
  each_tile(kRunSlack * options.max_work, true,
            [&](Renderer& renderer, int band, const Region& region, const Items& lines,
                const Items& dots) {
              // Room for Cairo, and for the band's tile and region lists (a few levels): before the
              // first band, and before every heavy one (where our lists grow). Not before every
              // light band: a 64 MB malloc a band costs seconds on a tall, thin image (minutes
              // under ASan).
              const std::size_t pieces = lines.size() + dots.size();
              if (region.x0 == 0 && (band == 0 || pieces > kMaxPieces)) {
                ensure_headroom(16 * sizeof(std::uint32_t) * pieces);
              }
              renderer.render(region, lines, dots);
            });
  report_progress(options.progress, "raster", 1.0);
  return out;
}

// Pen taps (strokes that stay on one point) are filled as discs of the pen's width: Cairo's
// round cap of a zero-length stroke is a coarser polygon (about 1 % less ink at 1-2 px).
// Only when the drawing's dots, if any, have that same diameter.
std::optional<Drawing> taps_as_dots(const Drawing& d) {
  if (!d.dots.empty() && d.dot_diameter != d.line_width) return std::nullopt;
  if (std::none_of(d.lines.begin(), d.lines.end(), is_tap)) return std::nullopt;
  Drawing out = d;
  out.lines.clear();
  for (const Polyline& l : d.lines) {
    if (is_tap(l)) {
      out.dots.push_back(l.points[0]);
    } else {
      out.lines.push_back(l);
    }
  }
  out.dot_diameter = d.line_width;
  return out;
}

}  // namespace

Coverage rasterize(const Drawing& drawing, const RasterOptions& options) {
  try {
    if (const std::optional<Drawing> dots = taps_as_dots(drawing)) {
      return rasterize_regions(*dots, options);
    }
    return rasterize_regions(drawing, options);
  } catch (const std::bad_alloc&) {
    throw Error("raster", "out of memory");
  }
}

}  // namespace scribble
