// Compact decimal formatting for vector outputs: fixed decimals, trailing zeros trimmed,
// "-0" avoided. Locale-independent (std::to_chars).
#pragma once

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "scribble/error.hpp"
#include "scribble/geometry.hpp"

namespace scribble::detail {

// REQUIRES: 0 <= decimals <= 8. Any finite double fits the buffer in fixed notation (at most
// 309 integer digits); a non-finite one, which no output format can hold, throws Error.
inline void append_number(std::string& out, double v, int decimals) {
  char buf[400];
  if (!std::isfinite(v)) throw Error("output", "a coordinate or size is not a finite number");
  const double scale = std::pow(10.0, decimals);
  if (std::abs(v) < 1e15) v = std::round(v * scale) / scale;  // beyond, no fraction is left
  if (v == 0.0) v = 0.0;                                      // turns -0 into 0
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (res.ec != std::errc()) throw Error("output", "number does not fit the output format");
  char* end = res.ptr;
  if (decimals > 0) {
    while (end > buf && end[-1] == '0') --end;
    if (end > buf && end[-1] == '.') --end;
  }
  out.append(buf, end);
}

// "x y" of a point.
inline void append_point(std::string& out, const Point& p, int decimals) {
  append_number(out, p.x, decimals);
  out += ' ';
  append_number(out, p.y, decimals);
}

}  // namespace scribble::detail
