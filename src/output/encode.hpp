// In-memory encoding behind write_drawing, for tests and fuzzers that check the bytes.
#pragma once

#include <string>
#include <vector>

#include "scribble/drawing.hpp"
#include "scribble/gcode.hpp"
#include "scribble/write.hpp"

namespace scribble::detail {

// The bytes write_drawing writes for a vector format (SVG, EPS, PDF, HPGL, G-code), after the
// same checks; `name` is the subject of errors. Throws Error for PNG.
std::string encode_vector(const Drawing& drawing, Format format, const WriteOptions& options,
                          const std::string& name);

// The G-code for `drawing` (mm_per_unit millimetres per unit) with `layers` from split_layers;
// a pen change (park, M0) between layers. The drawing's dots follow the last layer.
std::string encode_gcode(const Drawing& drawing, double mm_per_unit,
                         const std::vector<Drawing>& layers, const GcodeOptions& gcode);

}  // namespace scribble::detail
