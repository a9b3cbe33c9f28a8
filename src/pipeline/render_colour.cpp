// render_colour(): separation into one coverage map per pen, then the grey pipeline per pen
// (pre-processing, CCCVT, the style, equal ink and calibration against that pen's coverage).
// Sharing the count by ink keeps the point spacing per unit of ink the same for every pen.
#include <algorithm>
#include <cmath>
#include <string>

#include "scribble/error.hpp"
#include "scribble/evaluate.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/style.hpp"

namespace scribble {

void ColourOptions::validate() const {
  if (pens.empty() || pens.size() > static_cast<std::size_t>(kMaxPens)) {
    throw OptionError("pens", "must be 1.." + std::to_string(kMaxPens) + " pens");
  }
  for (const Pen& p : pens) {
    if (!(p.width_mm >= 0.0 && p.width_mm <= 100.0)) {
      throw OptionError("pens", "pen '" + p.name + "': width must be 0..100 mm");
    }
  }
  separation.validate();
}

namespace {

constexpr double kMinInkShare = 1.0 / 2000.0;
// A net's segment is dropped where its pen's coverage, blurred at the pen's point spacing, is
// below this at the segment's midpoint.
constexpr double kSupport = 0.03;
constexpr int kSeedStride = 7919;

// Each pen's render reads its coverage as darkness in this space (coverage is linear already).
constexpr ToneSpace kCoverageSpace = ToneSpace::kPixel;

// The pen's coverage as the grey image render() reads back as that darkness.
Image coverage_image(const DensityMap& coverage) {
  Image img;
  img.width = coverage.width();
  img.height = coverage.height();
  img.grey.resize(coverage.values().size());
  for (std::size_t i = 0; i < img.grey.size(); ++i) {
    img.grey[i] = static_cast<float>(grey_of_darkness(coverage.values()[i], kCoverageSpace));
  }
  return img;
}

// A net (not one stroke) covers its whole frame: over regions where a pen has (almost) no ink,
// CCCVT makes its cells huge, and their long edges cross what the pen should leave white (on
// retina with voronoi, black's few cells spanned the red disc). Those segments are dropped and
// equal ink is solved again. Only with a free line width: a pen's width is fixed.
bool clips(const RenderOptions& o) {
  const StyleInfo& s = style_info(o.connect.style);
  return s.family == StyleFamily::kPointGraph && !s.one_stroke && !(o.plot.pen_width_mm > 0.0) &&
         !(o.ink.fixed_width > 0.0);
}

void clip_to_support(RenderResult& r, const DensityMap& coverage, const RenderOptions& o) {
  const int w = coverage.width(), h = coverage.height();
  const double spacing = std::sqrt(static_cast<double>(w) * h / std::max(1, r.count));
  const std::vector<double> support = gaussian_blur(coverage.values(), w, h, spacing);
  auto inked = [&](const Point& a, const Point& b) {
    const int x = std::clamp(static_cast<int>((a.x + b.x) / 2.0), 0, w - 1);
    const int y = std::clamp(static_cast<int>((a.y + b.y) / 2.0), 0, h - 1);
    return support[static_cast<std::size_t>(y) * w + x] >= kSupport;
  };
  Drawing out = r.drawing;
  out.lines.clear();
  for (const Polyline& line : r.drawing.lines) {
    const std::size_t n = line.points.size();
    const std::size_t segments = line.closed ? n : n - 1;
    Polyline run;
    for (std::size_t i = 0; i < segments; ++i) {
      const Point& a = line.points[i];
      const Point& b = line.points[(i + 1) % n];
      if (inked(a, b)) {
        if (run.points.empty()) run.points.push_back(a);
        run.points.push_back(b);
        continue;
      }
      if (run.points.size() >= 2) out.lines.push_back(std::move(run));
      run = Polyline{};
    }
    if (run.points.size() >= 2) out.lines.push_back(std::move(run));
  }
  InkOptions ink = o.ink;
  ink.target_ink = coverage.total();
  r.ink = apply_equal_ink(out, ink);
  r.drawing = std::move(out);
  r.plot = plot(r.drawing, o.plot);
}

// Pen k's share of the job: its stages prefixed by its name, its fraction scaled.
ProgressCallback pen_progress(const ProgressCallback& progress, const std::string& name,
                              double done, double share) {
  if (!progress) return {};
  return [=](const Progress& p) {
    const std::string stage = name + " " + std::string(p.stage);
    Progress q = p;
    q.stage = stage;
    q.job = p.job < 0 ? -1.0 : done + share * p.job;
    return progress(q);
  };
}

}  // namespace

ColourRenderResult render_colour(const Image& image, const ColourOptions& colour,
                                 const RenderOptions& options) {
  colour.validate();
  options.validate();
  ColourRenderResult result;
  result.separation = separate(image, colour.pens, colour.separation);
  double total = 0.0;
  for (const DensityMap& m : result.separation.coverage) total += m.total();
  if (!(total > 0.0)) throw Error("image", "has no ink (it is all white)");
  double done = 0.0;
  for (std::size_t k = 0; k < colour.pens.size(); ++k) {
    PenRender pr;
    pr.pen = colour.pens[k];
    const DensityMap& coverage = result.separation.coverage[k];
    pr.target_ink = coverage.total();
    const double share = pr.target_ink / total;
    RenderOptions o = options;
    o.tone_space = kCoverageSpace;  // the coverage is the darkness to draw
    o.stipple.count = static_cast<int>(std::lround(options.stipple.count * share));
    if (pr.pen.width_mm > 0.0) o.plot.pen_width_mm = pr.pen.width_mm;
    const bool pen = o.plot.pen_width_mm > 0.0;
    pr.drawn = share >= kMinInkShare && (pen || o.stipple.count >= kMinPenPoints);
    if (pr.drawn) {
      o.stipple.count = std::max(o.stipple.count, kMinPenPoints);
      const auto seed_offset = static_cast<std::uint64_t>(k) * kSeedStride;
      o.stipple.seed += seed_offset;
      o.connect.tour.seed += seed_offset;
      o.progress = pen_progress(options.progress, pr.pen.name, done, share);
      pr.render = render(coverage_image(coverage), o);
      if (clips(o)) clip_to_support(pr.render, coverage, o);
      pr.render.plot.tone_space.reset();  // a layer of a colour file, measured in colour
    }
    done += share;
    result.pens.push_back(std::move(pr));
  }
  return result;
}

}  // namespace scribble
