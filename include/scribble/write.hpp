// Writers: a Drawing to SVG, EPS, PDF or PNG. Every file is written atomically.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scribble/drawing.hpp"

namespace scribble {

enum class Format { kSvg, kEps, kPdf, kPng, kHpgl, kGcode };

// Lower-cased extension of the last component of `path`, without the dot ("" when none).
std::string extension_of(const std::string& path);

// By extension (.svg .eps .ps .pdf .png .hpgl .plt .gcode .nc, case-insensitive); throws
// Error(path, ...) otherwise.
Format format_for_path(const std::string& path);
// By extension without the dot ("svg", "EPS", "gcode", ...); throws Error(what, ...) otherwise.
Format format_for_extension(const std::string& extension, const std::string& what);

struct WriteOptions {
  // Physical width of the drawing in millimetres (height follows the aspect ratio);
  // SVG width/height attributes, EPS/PDF page size. <= 0 means 0.25 mm per pixel.
  double width_mm = 0.0;
  // PNG only: output pixels per drawing unit (1 = the input image's size).
  double png_scale = 1.0;
  // EPS only: an explicit %%BoundingBox (x0 y0 x1 y1) in drawing units, drawn unscaled with
  // the drawing's y axis kept as-is (the paper's appendix program). Empty when x1 <= x0.
  double bbox[4] = {0, 0, 0, 0};
  // SVG, HPGL, G-code: strokes are split into layers of at most this drawn length (drawing
  // units) — one Inkscape layer / pen change each. <= 0: one layer.
  double layer_split_length = 0.0;
  // G-code: commands for pen up and pen down, feed rates in mm/min. Coordinates in mm, origin
  // bottom-left, y up. HPGL: 40 plotter units per mm, y up, SP<layer> per layer.
  std::string gcode_pen_up = "G0 Z2";
  std::string gcode_pen_down = "G1 Z0 F600";
  double gcode_feed = 1500.0;
  double gcode_travel_feed = 3000.0;

  // Throws Error naming the field's flag unless every value is finite and in range: sizes up
  // to limits::kMaxPhysicalMm, feeds in (0, limits::kMaxFeed], pen commands one printable line.
  void validate() const;
};

// Writes `drawing` as `format` to `path` ("-" = stdout). Throws Error before writing anything
// when the options are invalid or the drawing has a non-finite coordinate or size.
void write_drawing(const Drawing& drawing, const std::string& path, Format format,
                   const WriteOptions& options = {});
// Same, format from the extension.
void write_drawing(const Drawing& drawing, const std::string& path,
                   const WriteOptions& options = {});

}  // namespace scribble
