// In-memory encoding behind write_drawing, for tests and fuzzers that check the bytes.
#pragma once

#include <string>

#include "scribble/drawing.hpp"
#include "scribble/write.hpp"

namespace scribble::detail {

// The bytes write_drawing writes for a vector format (SVG, EPS, PDF, HPGL, G-code), after the
// same checks; `name` is the subject of errors. Throws Error for PNG.
std::string encode_vector(const Drawing& drawing, Format format, const WriteOptions& options,
                          const std::string& name);

}  // namespace scribble::detail
