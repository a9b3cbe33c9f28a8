// Length units: one table for parsing, printing and the page sizes' own units.
#include "scribble/units.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "scribble/error.hpp"
#include "scribble/names.hpp"

namespace scribble {

std::span<const LengthUnitInfo> length_units() {
  static constexpr std::array<LengthUnitInfo, 6> kUnits{{
      {LengthUnit::kMm, "mm", 1.0},
      {LengthUnit::kCm, "cm", 10.0},
      {LengthUnit::kM, "m", 1000.0},
      {LengthUnit::kIn, "in", 25.4},
      {LengthUnit::kPt, "pt", 25.4 / 72.0},
      {LengthUnit::kPx, "px", 25.4 / 96.0},
  }};
  return kUnits;
}

const LengthUnitInfo& unit_info(LengthUnit unit) {
  return length_units()[static_cast<std::size_t>(unit)];
}

Length parse_length(std::string_view text, const std::string& field) {
  auto fail = [&] {
    return OptionError(field,
                       "expected a length such as 0.3, 0.3mm, 1cm, 2m, 0.5in, 12pt or 96px, "
                       "got '" +
                           std::string(text) + "'");
  };
  std::string_view s = text;
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end == s.data()) throw fail();
  std::string_view unit(end, static_cast<std::size_t>(s.data() + s.size() - end));
  while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.front()))) {
    unit.remove_prefix(1);
  }
  Length out;
  if (!unit.empty()) {
    bool known = false;
    for (const LengthUnitInfo& u : length_units()) {
      if (same_name(unit, u.name)) out.unit = u.unit, known = true;
    }
    if (!known) throw fail();
  }
  out.mm = value * unit_info(out.unit).mm;
  if (!std::isfinite(out.mm) || out.mm < 0.0) {
    throw OptionError(field, "must be a finite length >= 0, got '" + std::string(text) + "'");
  }
  return out;
}

std::string format_length(double mm, LengthUnit unit, int significant) {
  const LengthUnitInfo& u = unit_info(unit);
  const double v = mm / u.mm;
  // Fixed notation with `significant` digits, never an exponent; trailing zeros trimmed.
  const int magnitude =
      v != 0.0 && std::isfinite(v) ? static_cast<int>(std::floor(std::log10(std::abs(v)))) : 0;
  const int decimals = std::clamp(significant - 1 - magnitude, 0, 6);
  char text[400];
  int n = std::snprintf(text, sizeof text, "%.*f", decimals, v);
  n = std::clamp(n, 0, static_cast<int>(sizeof text) - 1);
  if (decimals > 0) {
    while (n > 0 && text[n - 1] == '0') --n;
    if (n > 0 && text[n - 1] == '.') --n;
  }
  return std::string(text, static_cast<std::size_t>(n)) + " " + std::string(u.name);
}

}  // namespace scribble
