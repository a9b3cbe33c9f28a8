// The plot stage: placement on the page, stroke optimisation in the frame the plotter uses
// (its origin is where the pen starts and ends), statistics and the time estimate.
#include "scribble/plot.hpp"

#include <algorithm>
#include <cmath>

#include "scribble/error.hpp"
#include "scribble/limits.hpp"

namespace scribble {
namespace {

constexpr double kDefaultMmPerUnit = 0.25;

bool positive_finite(double v) { return v > 0.0 && std::isfinite(v); }

}  // namespace

double plot_seconds(const PlotStats& s, const PlotSpeeds& v) {
  return s.drawn_length / v.draw_mm_per_s + s.travel_length / v.travel_mm_per_s +
         static_cast<double>(s.strokes) * v.seconds_per_lift;
}

PlotStats in_mm(PlotStats s, double mm_per_unit) {
  s.drawn_length *= mm_per_unit;
  s.travel_length *= mm_per_unit;
  return s;
}

void PlotOptions::validate() const {
  if (page) page->validate();
  if (!(width_mm >= 0.0) || !(width_mm <= limits::kMaxPhysicalMm)) {
    throw OptionError("width_mm", "must be a physical width in mm (0.." +
                                      std::to_string(static_cast<long>(limits::kMaxPhysicalMm)) +
                                      ")");
  }
  if (!positive_finite(speeds.draw_mm_per_s)) {
    throw OptionError("draw_mm_per_s", "must be a positive speed in mm/s");
  }
  if (!positive_finite(speeds.travel_mm_per_s)) {
    throw OptionError("travel_mm_per_s", "must be a positive speed in mm/s");
  }
  if (!(pen_width_mm >= 0.0) || !(pen_width_mm <= limits::kMaxPhysicalMm)) {
    throw OptionError("pen_width_mm", "must be a positive width in mm");
  }
  if (!(dot_size_mm >= 0.0) || !(dot_size_mm <= limits::kMaxPhysicalMm)) {
    throw OptionError("dot_size_mm", "must be a diameter in mm");
  }
  if (dot_size_mm > 0.0 && !(dot_size_mm >= pen_width_mm && pen_width_mm > 0.0)) {
    throw OptionError("dot_size_mm", "needs a pen width, and a pen no wider than the dot");
  }
  if (!(speeds.seconds_per_lift >= 0.0) || !std::isfinite(speeds.seconds_per_lift)) {
    throw OptionError("seconds_per_lift", "must be a time in seconds >= 0");
  }
}

double plot_mm_per_unit(double width, double height, const PlotOptions& o) {
  if (o.page) {
    Drawing frame;
    frame.width = width, frame.height = height;
    return page_scale(frame, *o.page);
  }
  return o.width_mm > 0.0 ? o.width_mm / width : kDefaultMmPerUnit;
}

PlotResult plot(const Drawing& drawing, const PlotOptions& o) {
  o.validate();
  PlotResult r;
  if (o.page) {
    r.placement = placement_on_page(drawing.width, drawing.height, *o.page);
    r.drawing = place(drawing, *r.placement, o.page->width_mm, o.page->height_mm);
    r.mm_per_unit = 1.0;
  } else {
    r.drawing = drawing;
    r.mm_per_unit = plot_mm_per_unit(drawing.width, drawing.height, o);
  }
  if (o.pen_width_mm > 0.0) {
    // As render() refuses it: a pen (or dot) that wide draws no picture.
    const double widest = std::max(o.pen_width_mm, o.dot_size_mm) / r.mm_per_unit;
    if (widest > std::max(r.drawing.width, r.drawing.height) / 4.0) {
      throw OptionError(o.dot_size_mm > o.pen_width_mm ? "dot_size_mm" : "pen_width_mm",
                        "is wider than a quarter of the drawing");
    }
    if (r.drawing.lines.empty()) {
      r.drawing.dot_diameter = (o.dot_size_mm > 0 ? o.dot_size_mm : o.pen_width_mm) / r.mm_per_unit;
    } else {
      r.drawing.line_width = o.pen_width_mm / r.mm_per_unit;
    }
  }
  r.width_mm = r.drawing.width * r.mm_per_unit;
  r.before = in_mm(plot_stats(r.drawing), r.mm_per_unit);
  if (o.optimize) {
    r.drawing = optimize_strokes(r.drawing);
    r.after = in_mm(plot_stats(r.drawing), r.mm_per_unit);
  } else {
    r.after = r.before;
  }
  if (o.pen_width_mm > 0.0 && o.pen_dots && !r.drawing.dots.empty()) {
    const double pen = o.pen_width_mm / r.mm_per_unit;
    const double per_dot =
        static_cast<double>(pen_dot(Point{}, r.drawing.dot_diameter, pen).points.size());
    if (per_dot * static_cast<double>(r.drawing.dots.size()) >
        static_cast<double>(limits::kMaxPoints)) {
      throw OptionError("dot_size_mm",
                        "drawing each dot as a spiral would take over 50 M vertices "
                        "(use a smaller dot, a wider pen or --pen-circles)");
    }
    r.drawing = dots_as_pen_strokes(r.drawing, pen);
    r.after = in_mm(plot_stats(r.drawing), r.mm_per_unit);
  }
  r.seconds = plot_seconds(r.after, o.speeds);
  return r;
}

}  // namespace scribble
