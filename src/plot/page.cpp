// Pages and layers: the drawing is turned, scaled to fit inside the page margins and aligned.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "scribble/error.hpp"
#include "scribble/limits.hpp"
#include "scribble/names.hpp"
#include "scribble/plot.hpp"

namespace scribble {
namespace {

struct NamedPage {
  const char* name;
  double w, h;  // mm, portrait
  LengthUnit unit;
};
constexpr NamedPage kPages[] = {
    {"a0", 841, 1189, LengthUnit::kMm},        {"a1", 594, 841, LengthUnit::kMm},
    {"a2", 420, 594, LengthUnit::kMm},         {"a3", 297, 420, LengthUnit::kMm},
    {"a4", 210, 297, LengthUnit::kMm},         {"a5", 148, 210, LengthUnit::kMm},
    {"a6", 105, 148, LengthUnit::kMm},         {"b4", 250, 353, LengthUnit::kMm},
    {"b5", 176, 250, LengthUnit::kMm},         {"letter", 215.9, 279.4, LengthUnit::kIn},
    {"legal", 215.9, 355.6, LengthUnit::kIn},  {"tabloid", 279.4, 431.8, LengthUnit::kIn},
    {"ledger", 279.4, 431.8, LengthUnit::kIn},
};

std::string lower(std::string_view text) {
  std::string s(text);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string page_names() {
  std::string names;
  for (const NamedPage& p : kPages) names += std::string(p.name) + ", ";
  return names + "or WxH with a unit (210x297mm, 11x17in)";
}

// "WxH", each number with an optional unit; a unit on the second side only applies to both.
bool parse_sides(const std::string& s, Page& page) {
  // The separating x is the one followed by a number ("800x600px" has another in "px").
  std::size_t x = std::string::npos;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (s[i] == 'x' && (std::isdigit(static_cast<unsigned char>(s[i + 1])) || s[i + 1] == '.')) {
      if (x != std::string::npos) return false;
      x = i;
    }
  }
  if (x == std::string::npos || x == 0) return false;
  std::string w = s.substr(0, x), h = s.substr(x + 1);
  const auto unit_start = [](const std::string& t) {
    return t.find_first_not_of("0123456789.+-e ");
  };
  if (unit_start(w) == std::string::npos && unit_start(h) != std::string::npos) {
    w += h.substr(unit_start(h));
  }
  try {
    const Length lw = parse_length(w, "page"), lh = parse_length(h, "page");
    page.width_mm = lw.mm;
    page.height_mm = lh.mm;
    page.unit = lh.unit;
  } catch (const OptionError&) {
    return false;
  }
  return true;
}

double align_offset(Align a, double room) {
  return a == Align::kStart ? 0.0 : a == Align::kEnd ? room : 0.5 * room;
}

}  // namespace

void Page::validate() const {
  if (!(width_mm > 0 && height_mm > 0 && width_mm <= limits::kMaxPhysicalMm &&
        height_mm <= limits::kMaxPhysicalMm)) {
    throw OptionError("page", "sides must be positive and at most 100 m");
  }
  const Margins& m = margin_mm;
  const bool finite = std::isfinite(m.top + m.right + m.bottom + m.left);
  if (!finite || !(std::min({m.top, m.right, m.bottom, m.left}) >= 0) ||
      !(m.left + m.right < width_mm) || !(m.top + m.bottom < height_mm)) {
    throw OptionError("margin_mm", "must be at least 0 and leave room on the page (" +
                                       format_length(width_mm, unit) + " x " +
                                       format_length(height_mm, unit) + ")");
  }
  if (rotate != 0 && rotate != 90 && rotate != 180 && rotate != 270) {
    throw OptionError("rotate", "must be 0, 90, 180 or 270 degrees");
  }
}

Page parse_page(std::string_view name, bool landscape) {
  Page page;
  bool found = false;
  for (const NamedPage& p : kPages) {
    if (same_name(name, p.name)) {
      page.width_mm = p.w, page.height_mm = p.h, page.unit = p.unit, found = true;
    }
  }
  if (!found && !parse_sides(lower(name), page)) {
    std::vector<std::string_view> names;
    for (const NamedPage& p : kPages) names.push_back(p.name);
    const std::string hint = did_you_mean(name, names);
    throw OptionError("page", "unknown page '" + std::string(name) + "'" +
                                  (hint.empty() ? "" : ", " + hint) + " (" + page_names() + ")");
  }
  if (!(page.width_mm > 0 && page.height_mm > 0) || page.width_mm > limits::kMaxPhysicalMm ||
      page.height_mm > limits::kMaxPhysicalMm) {
    throw OptionError("page",
                      "sides must be positive and at most 100 m, got '" + std::string(name) + "'");
  }
  // Named pages are portrait; WxH keeps the sides as given. Landscape: the longer side across.
  if (landscape && page.width_mm < page.height_mm) std::swap(page.width_mm, page.height_mm);
  return page;
}

Margins parse_margins(std::string_view text) {
  // Comma-separated pieces (none empty), each of one or more space-separated lengths.
  std::vector<double> v;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view piece = text.substr(start, comma - start);
    std::size_t items = 0;
    for (std::size_t i = 0; i < piece.size();) {
      const std::size_t b = piece.find_first_not_of(" \t", i);
      if (b == std::string_view::npos) break;
      const std::size_t e = std::min(piece.find_first_of(" \t", b), piece.size());
      v.push_back(parse_length(piece.substr(b, e - b), "margin_mm").mm);
      ++items;
      i = e;
    }
    if (items == 0 && (comma < text.size() || start > 0)) {
      throw OptionError("margin_mm", "has an empty item: '" + std::string(text) + "'");
    }
    if (comma == text.size()) break;
    start = comma + 1;
  }
  Margins m;
  switch (v.size()) {
    case 1:
      m = {v[0], v[0], v[0], v[0]};
      break;
    case 2:
      m = {v[0], v[1], v[0], v[1]};
      break;
    case 3:
      m = {v[0], v[1], v[2], v[1]};
      break;
    case 4:
      m = {v[0], v[1], v[2], v[3]};
      break;
    default:
      throw OptionError("margin_mm", "expected 1 to 4 lengths (top right bottom left), got '" +
                                         std::string(text) + "'");
  }
  return m;
}

void parse_align(std::string_view text, Page& page) {
  const std::string s = lower(text);
  Align x = Align::kCentre, y = Align::kCentre;
  bool ok = !s.empty(), set_x = false, set_y = false;
  std::string part;
  for (std::size_t i = 0; ok && i <= s.size(); ++i) {
    if (i < s.size() && s[i] != '-' && s[i] != ' ') {
      part += s[i];
      continue;
    }
    const bool vertical = part == "top" || part == "bottom";
    const bool horizontal = part == "left" || part == "right";
    if (vertical) {
      ok = !set_y;  // "top-bottom" contradicts itself
      y = part == "top" ? Align::kStart : Align::kEnd;
      set_y = true;
    } else if (horizontal) {
      ok = !set_x;
      x = part == "left" ? Align::kStart : Align::kEnd;
      set_x = true;
    } else if (part != "centre" && part != "center" && part != "middle") {
      ok = false;
    }
    part.clear();
  }
  if (!ok) {
    throw OptionError("align",
                      "expected centre, top, bottom, left, right or a corner such as "
                      "top-left, got '" +
                          std::string(text) + "'");
  }
  page.align_x = x;
  page.align_y = y;
}

Placement placement_on_page(double width, double height, const Page& page) {
  Placement pl;
  pl.source_width = width;
  pl.source_height = height;
  pl.rotate = page.rotate;
  const bool turned = page.rotate == 90 || page.rotate == 270;
  const double w = turned ? height : width, h = turned ? width : height;
  const Margins& m = page.margin_mm;
  const double room_w = page.width_mm - m.left - m.right;
  const double room_h = page.height_mm - m.top - m.bottom;
  pl.scale = std::min(room_w / w, room_h / h);
  pl.x = m.left + align_offset(page.align_x, room_w - pl.scale * w);
  pl.y = m.top + align_offset(page.align_y, room_h - pl.scale * h);
  return pl;
}

double page_scale(const Drawing& d, const Page& page) {
  return placement_on_page(d.width, d.height, page).scale;
}

Drawing place_on_page(const Drawing& d, const Page& page) {
  return place(d, placement_on_page(d.width, d.height, page), page.width_mm, page.height_mm);
}

std::vector<Drawing> split_layers(const Drawing& d, double max_length) {
  if (!(max_length > 0)) return {d};
  Drawing layer = d;
  layer.lines.clear();
  std::vector<Drawing> out;
  double length = 0.0;
  for (const Polyline& l : d.lines) {
    const double len = drawn_length(l);
    if (!layer.lines.empty() && length + len > max_length) {
      out.push_back(layer);
      out.back().dots.clear();  // the dots go with the last layer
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
