// Pages and layers: the drawing is scaled to fit inside the page margins and centred.
#include <algorithm>
#include <cmath>
#include <string>

#include "scribble/error.hpp"
#include "scribble/plot.hpp"

namespace scribble {
namespace {

struct NamedPage {
  const char* name;
  double w, h;
};
constexpr NamedPage kPages[] = {
    {"a5", 148, 210},         {"a4", 210, 297},        {"a3", 297, 420},         {"a2", 420, 594},
    {"letter", 215.9, 279.4}, {"legal", 215.9, 355.6}, {"tabloid", 279.4, 431.8}};

}  // namespace

Page parse_page(const std::string& name, bool landscape, double margin_mm) {
  Page page;
  std::string lower = name;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  bool found = false;
  for (const NamedPage& p : kPages) {
    if (lower == p.name) page.width_mm = p.w, page.height_mm = p.h, found = true;
  }
  if (!found) {
    std::string s = lower;
    if (s.size() > 2 && s.compare(s.size() - 2, 2, "mm") == 0) s.resize(s.size() - 2);
    const auto x = s.find('x');
    try {
      std::size_t u1 = 0, u2 = 0;
      if (x == std::string::npos) throw std::invalid_argument("no x");
      page.width_mm = std::stod(s.substr(0, x), &u1);
      page.height_mm = std::stod(s.substr(x + 1), &u2);
      if (u1 != x || u2 != s.size() - x - 1) throw std::invalid_argument("junk");
    } catch (const std::exception&) {
      throw OptionError(
          "page", "expected a4, a3, a5, a2, letter, legal, tabloid or WxHmm, got '" + name + "'");
    }
  }
  if (!(page.width_mm > 0 && page.height_mm > 0 && page.width_mm < 1e5 && page.height_mm < 1e5)) {
    throw OptionError("page", "sides must be positive and below 100 m");
  }
  if (landscape != (page.width_mm > page.height_mm)) std::swap(page.width_mm, page.height_mm);
  if (!(margin_mm >= 0) || 2 * margin_mm >= std::min(page.width_mm, page.height_mm)) {
    throw OptionError("margin_mm", "must be at least 0 and leave room on the page");
  }
  page.margin_mm = margin_mm;
  return page;
}

double page_scale(const Drawing& d, const Page& page) {
  const double w = page.width_mm - 2 * page.margin_mm, h = page.height_mm - 2 * page.margin_mm;
  return std::min(w / d.width, h / d.height);
}

Drawing place_on_page(const Drawing& d, const Page& page) {
  const double s = page_scale(d, page);
  const double ox = 0.5 * (page.width_mm - s * d.width);
  const double oy = 0.5 * (page.height_mm - s * d.height);
  Drawing out;
  out.width = page.width_mm;
  out.height = page.height_mm;
  out.line_width = d.line_width * s;
  out.dot_diameter = d.dot_diameter * s;
  auto map = [&](const Point& p) { return Point{ox + s * p.x, oy + s * p.y}; };
  out.lines.reserve(d.lines.size());
  for (const Polyline& l : d.lines) {
    Polyline m{{}, l.closed};
    m.points.reserve(l.points.size());
    for (const Point& p : l.points) m.points.push_back(map(p));
    out.lines.push_back(std::move(m));
  }
  for (const Point& p : d.dots) out.dots.push_back(map(p));
  return out;
}

std::vector<Drawing> split_layers(const Drawing& d, double max_length) {
  Drawing layer = d;
  layer.lines.clear();
  std::vector<Drawing> out;
  if (!(max_length > 0)) return {d};
  double length = 0.0;
  for (const Polyline& l : d.lines) {
    Drawing one = layer;
    one.lines = {l};
    const double len = total_length(one);
    if (!layer.lines.empty() && length + len > max_length) {
      out.push_back(layer);
      layer.lines.clear();
      length = 0.0;
    }
    layer.lines.push_back(l);
    length += len;
  }
  if (!layer.lines.empty() || out.empty()) out.push_back(std::move(layer));
  return out;
}

}  // namespace scribble
