// G-code: the dialect table and the writer. Coordinates in mm on the page, origin and axes as
// GcodeOptions says; every stroke is pen down, G1 moves, pen up.
#include "scribble/gcode.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "output/encode.hpp"
#include "output/number_format.hpp"
#include "scribble/error.hpp"
#include "scribble/limits.hpp"
#include "scribble/names.hpp"
#include "scribble/units.hpp"

namespace scribble {
namespace {

using detail::append_number;

GcodeOptions grbl_servo() {
  GcodeOptions g;
  g.pen_up = "M5";
  g.pen_down = "M3 S1000";
  g.dwell_s = 0.15;
  return g;
}

GcodeOptions marlin_z() {
  GcodeOptions g;
  g.pen_up = "G0 Z2 F1200";
  g.pen_down = "G1 Z0 F600";
  g.dwell_in_ms = true;
  g.feed_on_travel = true;
  return g;
}

GcodeOptions marlin_servo() {
  GcodeOptions g = marlin_z();
  g.pen_up = "M280 P0 S90";
  g.pen_down = "M280 P0 S30";
  g.wait_before_pen = true;
  g.dwell_s = 0.15;
  return g;
}

// A pen command is one short line of printable ASCII with its comments closed: it must not
// smuggle more commands into the file, overflow a controller's line buffer (GRBL's holds 80
// characters) or comment out what follows.
constexpr std::size_t kMaxPenCommand = 64;
std::string pen_command_fault(const std::string& s) {
  if (s.find_first_not_of(' ') == std::string::npos) return "must not be empty";
  if (s.size() > kMaxPenCommand) return "must be at most 64 characters (a controller's line)";
  const bool ascii = std::all_of(s.begin(), s.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u >= 0x20 && u < 0x7f;
  });
  if (!ascii) return "must be one line of printable ASCII";
  int depth = 0;
  for (char c : s) {
    depth += c == '(' ? 1 : c == ')' ? -1 : 0;
    if (depth < 0 || depth > 1) return "has unbalanced ( ) comments";
  }
  return depth == 0 ? "" : "has an unclosed ( comment";
}

const char* corner_name(Corner c) {
  switch (c) {
    case Corner::kTopLeft:
      return "top-left";
    case Corner::kBottomRight:
      return "bottom-right";
    case Corner::kTopRight:
      return "top-right";
    case Corner::kBottomLeft:
      break;
  }
  return "bottom-left";
}

}  // namespace

std::span<const GcodeDialect> gcode_dialects() {
  static const std::array<GcodeDialect, 4> kDialects{{
      {"grbl-z", "GRBL, pen on the Z axis (G0 without F: GRBL rapids at its own rate)",
       GcodeOptions{}},
      {"grbl-servo", "GRBL with a servo pen on the spindle output (M3 S down, M5 up, dwell)",
       grbl_servo()},
      {"marlin", "Marlin, pen on the Z axis (G0 with F, G4 P in ms)", marlin_z()},
      {"marlin-servo", "Marlin with a servo pen (M400, M280 P0 S angle, dwell)", marlin_servo()},
  }};
  return kDialects;
}

GcodeOptions gcode_dialect(std::string_view name) {
  std::vector<std::string_view> names;
  for (const GcodeDialect& d : gcode_dialects()) {
    if (same_name(name, d.name)) return d.options;
    names.push_back(d.name);
  }
  std::string list;
  for (std::string_view n : names) list += (list.empty() ? "" : ", ") + std::string(n);
  const std::string hint = did_you_mean(name, names);
  throw OptionError("gcode.dialect", "unknown G-code dialect '" + std::string(name) + "'" +
                                         (hint.empty() ? "" : ", " + hint) + " (known: " + list +
                                         ")");
}

void GcodeOptions::validate() const {
  const std::string feed_range =
      "must be in [1, " + std::to_string(static_cast<long>(limits::kMaxFeed)) + "] mm/min";
  if (!(feed >= 1.0) || !(feed <= limits::kMaxFeed)) throw OptionError("gcode.feed", feed_range);
  if (!(travel_feed >= 1.0) || !(travel_feed <= limits::kMaxFeed)) {
    throw OptionError("gcode.travel_feed", feed_range);
  }
  if (!(dwell_s == 0.0 || (dwell_s >= 0.001 && dwell_s <= limits::kMaxDwellSeconds))) {
    throw OptionError("gcode.dwell_s",
                      "must be 0 or a time in seconds, 0.001.." +
                          std::to_string(static_cast<int>(limits::kMaxDwellSeconds)));
  }
  if (const std::string why = pen_command_fault(pen_up); !why.empty()) {
    throw OptionError("gcode.pen_up", why);
  }
  if (const std::string why = pen_command_fault(pen_down); !why.empty()) {
    throw OptionError("gcode.pen_down", why);
  }
  if (park && !(std::abs(park->x) <= limits::kMaxPhysicalMm &&
                std::abs(park->y) <= limits::kMaxPhysicalMm)) {
    throw OptionError("gcode.park", "must be a machine position within +-100 m");
  }
}

Corner parse_corner(std::string_view text) {
  if (text == "bottom-left") return Corner::kBottomLeft;
  if (text == "top-left") return Corner::kTopLeft;
  if (text == "bottom-right") return Corner::kBottomRight;
  if (text == "top-right") return Corner::kTopRight;
  throw OptionError(
      "gcode.origin",
      "expected bottom-left, top-left, bottom-right or top-right, got '" + std::string(text) + "'");
}

void parse_mirror(std::string_view m, GcodeOptions& g) {
  if (m != "x" && m != "y" && m != "xy" && m != "none") {
    throw OptionError("gcode.mirror", "expected x, y, xy or none, got '" + std::string(m) + "'");
  }
  g.mirror_x = m == "x" || m == "xy";
  g.mirror_y = m == "y" || m == "xy";
}

Point parse_park(std::string_view text) {
  const auto comma = text.find(',');
  if (comma == std::string_view::npos) {
    throw OptionError("gcode.park", "expected X,Y (mm), got '" + std::string(text) + "'");
  }
  auto coordinate = [](std::string_view s) {
    const bool negative = !s.empty() && s[0] == '-';  // machine coordinates may be negative
    if (negative) s.remove_prefix(1);
    const double mm = parse_length(s, "gcode.park").mm;
    return negative ? -mm : mm;
  };
  return {coordinate(text.substr(0, comma)), coordinate(text.substr(comma + 1))};
}

PlotSpeeds gcode_speeds(const GcodeOptions& g, const PlotSpeeds& lift) {
  PlotSpeeds s;
  s.draw_mm_per_s = g.feed / 60.0;
  s.travel_mm_per_s = g.travel_feed / 60.0;
  s.seconds_per_lift = lift.seconds_per_lift + 2.0 * g.dwell_s;
  return s;
}

namespace detail {

std::string encode_gcode(const Drawing& d, double mm_per_unit, const std::vector<Drawing>& layers,
                         const GcodeOptions& g) {
  const double page_w = d.width * mm_per_unit, page_h = d.height * mm_per_unit;
  const bool right = g.origin == Corner::kBottomRight || g.origin == Corner::kTopRight;
  const bool bottom = g.origin == Corner::kBottomLeft || g.origin == Corner::kBottomRight;
  auto machine = [](double x, double y) {  // " X… Y…" in machine mm
    std::string t = " X";
    append_number(t, x, 3);
    t += " Y";
    append_number(t, y, 3);
    return t;
  };
  auto xy = [&](const Point& p) {
    double x = p.x * mm_per_unit, y = p.y * mm_per_unit;  // page mm, y down
    if (g.mirror_x) x = page_w - x;
    if (g.mirror_y) y = page_h - y;
    return machine(right ? page_w - x : x, bottom ? page_h - y : y);
  };
  std::string travel_f;
  if (g.feed_on_travel) {
    travel_f = " F";
    append_number(travel_f, g.travel_feed, 3);
  }
  std::string feed = " F";
  append_number(feed, g.feed, 3);
  std::string dwell;
  if (g.dwell_s > 0) {
    dwell = "G4 P";
    append_number(dwell, g.dwell_in_ms ? std::round(g.dwell_s * 1000.0) : g.dwell_s, 3);
    dwell += '\n';
  }
  const std::string wait = g.wait_before_pen ? "M400\n" : "";
  const std::string up = wait + g.pen_up + "\n" + dwell, down = wait + g.pen_down + "\n" + dwell;
  const Point rest = g.park.value_or(Point{0.0, 0.0});
  const std::string park = "G0" + machine(rest.x, rest.y) + travel_f + "\n";
  std::string s = "; scribble G-code, mm, origin " + std::string(corner_name(g.origin)) + " of a ";
  append_number(s, page_w, 1);
  s += " x ";
  append_number(s, page_h, 1);
  s += " mm page\nG21\nG90\n" + up;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    if (k > 0) s += "; layer " + std::to_string(k + 1) + ": change pen\n" + park + "M0\n";
    for (const Polyline& l : layers[k].lines) {
      if (l.points.empty()) continue;
      s += "G0" + xy(l.points[0]) + travel_f + "\n" + down;
      const std::size_t n = l.points.size();
      bool first = true;
      for (std::size_t i = 1; i < n + (l.closed ? 1 : 0); ++i) {
        if (l.points[i % n] == l.points[i - 1]) continue;  // a tap stays put
        s += "G1" + xy(l.points[i % n]) + (first ? feed : std::string()) + "\n";
        first = false;
      }
      s += up;
    }
  }
  for (const Point& p : d.dots) s += "G0" + xy(p) + travel_f + "\n" + down + up;
  s += park;
  return s;
}

}  // namespace detail
}  // namespace scribble
