#include "output/cairo_paint.hpp"

#include <numbers>

namespace scribble::detail {

void paint_drawing(cairo_t* c, const Drawing& drawing) {
  if (!drawing.lines.empty() && drawing.line_width > 0) {
    for (const Polyline& line : drawing.lines) {
      if (line.points.empty()) continue;
      cairo_move_to(c, line.points[0].x, line.points[0].y);
      for (std::size_t i = 1; i < line.points.size(); ++i) {
        cairo_line_to(c, line.points[i].x, line.points[i].y);
      }
      if (line.points.size() == 1) cairo_line_to(c, line.points[0].x, line.points[0].y);
      if (line.closed) cairo_close_path(c);
    }
    cairo_set_line_width(c, drawing.line_width);
    cairo_set_line_cap(c, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(c, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(c);
  }
  if (!drawing.dots.empty() && drawing.dot_diameter > 0) {
    const double r = drawing.dot_diameter / 2.0;
    for (const Point& p : drawing.dots) {
      cairo_new_sub_path(c);
      cairo_arc(c, p.x, p.y, r, 0.0, 2.0 * std::numbers::pi);
    }
    cairo_set_fill_rule(c, CAIRO_FILL_RULE_WINDING);
    cairo_fill(c);
  }
}

}  // namespace scribble::detail
