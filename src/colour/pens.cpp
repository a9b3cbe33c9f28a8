// Pens from text: named sets, colour lists ("#rrggbb", "#rgb", names) and pen files.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/output_file.hpp"
#include "scribble/colour.hpp"
#include "scribble/error.hpp"
#include "scribble/limits.hpp"

namespace scribble {
namespace {

struct NamedColour {
  std::string_view name;
  std::string_view hex;
};

// Process inks first (the cmyk set's colours are the typical fineliner inks).
constexpr NamedColour kColours[] = {
    {"cyan", "#00a0e0"},  {"magenta", "#e0007a"}, {"yellow", "#ffe600"}, {"black", "#000000"},
    {"red", "#e02020"},   {"green", "#00a050"},   {"blue", "#2040c0"},   {"orange", "#ff8000"},
    {"brown", "#805030"}, {"purple", "#702090"},  {"pink", "#ff80c0"},   {"grey", "#808080"},
    {"gray", "#808080"},
};

struct PenSet {
  std::string_view name;
  std::string_view colours;
};

constexpr PenSet kSets[] = {{"cmyk", "cyan,magenta,yellow,black"}, {"cmy", "cyan,magenta,yellow"}};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string trimmed(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return std::string(s.substr(a, b - a + 1));
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// "#rrggbb" or "#rgb" (lower case); false otherwise.
bool parse_hex(const std::string& s, Rgb& out) {
  if (s.empty() || s[0] != '#' || (s.size() != 7 && s.size() != 4)) return false;
  const bool short_form = s.size() == 4;
  double v[3];
  for (int k = 0; k < 3; ++k) {
    const int hi = hex_digit(s[short_form ? 1 + k : 1 + 2 * k]);
    const int lo = hex_digit(s[short_form ? 1 + k : 2 + 2 * k]);
    if (hi < 0 || lo < 0) return false;
    v[k] = (16 * hi + lo) / 255.0;
  }
  out = {v[0], v[1], v[2]};
  return true;
}

// One colour: a name or a hex code. Names the pen after the colour's name (or its code).
Pen parse_colour(const std::string& text) {
  const std::string s = lower(text);
  Pen pen;
  for (const NamedColour& c : kColours) {
    if (s == c.name) {
      parse_hex(std::string(c.hex), pen.colour);
      pen.name = s;
      return pen;
    }
  }
  if (!parse_hex(s, pen.colour)) {
    std::string names;
    for (const NamedColour& c : kColours)
      names += (names.empty() ? "" : ", ") + std::string(c.name);
    throw OptionError("pens", "'" + text + "' is not a colour (#rrggbb, #rgb or one of " + names +
                                  "; sets: cmyk, cmy)");
  }
  pen.name = hex_colour(pen.colour);
  return pen;
}

void check_pens(const std::vector<Pen>& pens) {
  if (pens.empty()) throw OptionError("pens", "no pen given");
  if (pens.size() > static_cast<std::size_t>(kMaxPens)) {
    throw OptionError("pens", "at most " + std::to_string(kMaxPens) + " pens, got " +
                                  std::to_string(pens.size()));
  }
  for (std::size_t i = 0; i < pens.size(); ++i) {
    const Rgb& c = pens[i].colour;
    if (std::min({c.r, c.g, c.b}) >= 254.5 / 255.0) {
      throw OptionError("pens", "pen '" + pens[i].name + "' is white: it lays down no ink");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (hex_colour(pens[j].colour) == hex_colour(c)) {
        throw OptionError("pens", "the colour " + hex_colour(c) + " is given twice");
      }
    }
    if (!(pens[i].width_mm >= 0.0 && pens[i].width_mm <= 100.0)) {
      throw OptionError("pens", "pen '" + pens[i].name + "': width must be 0..100 mm");
    }
  }
}

}  // namespace

std::string hex_colour(const Rgb& c) {
  char s[8];
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  std::snprintf(s, sizeof s, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return s;
}

std::vector<std::string_view> colour_names() {
  std::vector<std::string_view> names;
  for (const NamedColour& c : kColours) names.push_back(c.name);
  return names;
}

std::vector<Pen> parse_pens(std::string_view text) {
  std::string list = lower(trimmed(text));
  for (const PenSet& set : kSets) {
    if (list == set.name) list = set.colours;
  }
  std::vector<Pen> pens;
  std::size_t start = 0;
  while (start <= list.size()) {
    const auto comma = std::min(list.find(',', start), list.size());
    const std::string item = trimmed(std::string_view(list).substr(start, comma - start));
    if (item.empty()) throw OptionError("pens", "an empty colour in '" + std::string(text) + "'");
    pens.push_back(parse_colour(item));
    if (pens.size() > static_cast<std::size_t>(kMaxPens)) break;
    start = comma + 1;
  }
  check_pens(pens);
  return pens;
}

std::vector<Pen> parse_pen_file(std::string_view text, const std::string& name) {
  std::vector<Pen> pens;
  std::size_t start = 0;
  int number = 0;
  while (start < text.size()) {
    const auto end = std::min(text.find('\n', start), text.size());
    const std::string line = trimmed(text.substr(start, end - start));
    start = end + 1;
    ++number;
    if (line.empty() || line[0] == '#') continue;
    auto fail = [&](const std::string& why) {
      throw Error(name, "line " + std::to_string(number) + ": " + why);
    };
    char pen_name[65] = "", colour[65] = "";
    double width = 0.0;
    char extra = 0;
    const int n = std::sscanf(line.c_str(), "%64s %64s %lf %c", pen_name, colour, &width, &extra);
    if (n < 2 || n > 3) fail("expected 'name colour [width_mm]'");
    Pen pen;
    try {
      pen = parse_colour(colour);
    } catch (const Error& e) {
      fail(e.reason());
    }
    pen.name = pen_name;
    if (!(width >= 0.0 && width <= 100.0)) fail("the width must be 0..100 mm");
    pen.width_mm = width;
    pens.push_back(pen);
  }
  check_pens(pens);
  return pens;
}

std::vector<Pen> read_pen_file(const std::string& path) {
  const std::string text = detail::read_input(path, limits::kPenFileBytes, detail::Content::kText);
  return parse_pen_file(text, path);
}

std::array<double, 3> absorption(const Rgb& p) {
  return {1.0 - srgb_to_linear(p.r), 1.0 - srgb_to_linear(p.g), 1.0 - srgb_to_linear(p.b)};
}

std::array<double, 3> multiply_reflectance(const std::vector<Pen>& pens,
                                           const std::vector<double>& c) {
  std::array<double, 3> r = {1.0, 1.0, 1.0};
  for (std::size_t k = 0; k < pens.size(); ++k) {
    const std::array<double, 3> a = absorption(pens[k].colour);
    for (int ch = 0; ch < 3; ++ch) r[ch] *= 1.0 - c[k] * a[ch];
  }
  return r;
}

}  // namespace scribble
