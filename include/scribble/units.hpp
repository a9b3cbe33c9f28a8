// Physical lengths as users write them: "0.3" (mm), "0.3mm", "1cm", "2m", "0.5in", "12pt",
// "96px".
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace scribble {

enum class LengthUnit { kMm, kCm, kM, kIn, kPt, kPx };

struct LengthUnitInfo {
  LengthUnit unit;
  std::string_view name;  // as written after a number
  double mm;              // millimetres in one unit (px = 1/96 in, pt = 1/72 in: CSS)
};
std::span<const LengthUnitInfo> length_units();
const LengthUnitInfo& unit_info(LengthUnit unit);

struct Length {
  double mm = 0.0;
  LengthUnit unit = LengthUnit::kMm;  // the unit it was written in (mm for a bare number)
};

// A finite length >= 0 with an optional unit (case-insensitive, spaces allowed before it);
// a bare number is millimetres. Throws OptionError(field, ...) otherwise.
Length parse_length(std::string_view text, const std::string& field);

// `mm` in `unit` with `significant` digits and the unit's name: "0.3 mm", "0.0118 in".
std::string format_length(double mm, LengthUnit unit, int significant = 3);

}  // namespace scribble
