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

// One pen's strokes in an SVG: its layers are labelled "<number> <name>" (split by
// WriteOptions::layer_split_length), its dots "<number> <dots_name>"; `colour` is the CSS
// stroke/fill; `multiply` sets mix-blend-mode: multiply on its groups.
struct SvgPen {
  const Drawing* drawing = nullptr;
  std::string name, dots_name, colour;
  bool multiply = false;
};
// The SVG of `pens` over `frame`'s width and height, in order.
std::string svg_document(const Drawing& frame, const std::vector<SvgPen>& pens,
                         const WriteOptions& options);
// HPGL over `frame`: SP<k> before layers[k - 1], then `dots` as pen taps.
std::string hpgl_document(const Drawing& frame, const std::vector<Drawing>& layers,
                          const std::vector<Point>& dots, const WriteOptions& options);
// Throws Error(path, ...) for an empty or non-finite frame, width or coordinate.
void check_drawing(const Drawing& drawing, const std::string& path);
// The drawing's physical width: options.width_mm, else 0.25 mm per unit.
double width_mm(const Drawing& drawing, const WriteOptions& options);

}  // namespace scribble::detail
