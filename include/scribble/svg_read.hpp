// Reading drawings back: the SVGs scribble writes (for evaluate, stats and the round-trip tests).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "scribble/drawing.hpp"

namespace scribble {

// Reads an SVG written by scribble (a small, strict subset of SVG):
//  - root <svg viewBox="minx miny W H"> (or unitless width/height) gives the frame;
//  - <path d> with M m L l H h V v Z z (implicit repeats, compact numbers), <line>,
//    <polyline>, <polygon> give polylines, stroked with stroke-width (attribute or style,
//    inherited from <g>, user units or px/mm/cm/in/pt/pc); stroke="none" skips them;
//  - <circle cx cy r> give dots (dot_diameter = 2r); fill="none" skips them;
//  - transform= (matrix, translate, scale, rotate; similarities only) on any element;
//  - hidden elements (display none), <defs>, <title>, <metadata>... are skipped; white or
//    unfilled <rect> backgrounds are ignored.
// All strokes must share one width and all dots one diameter (Drawing has one pen). Anything
// else (curves, arcs, <use>, <image>, dark rects, malformed XML or numbers, files over 64 MiB,
// over 16 M vertices) throws Error(path, "line N: reason"). Never crashes; memory is bounded
// by a small multiple of the file size.
Drawing read_svg_drawing(const std::string& path);
// The same for SVG text in memory; `name` is used in error messages.
Drawing parse_svg_drawing(std::string_view text, const std::string& name);

// The drawing and its physical scale: millimetres per user unit when the root's width has a
// unit (mm cm in pt pc px, px = 1/96 in), else 0. Page plots record where the source image lies
// on the page (the root's data-scribble-placement="W H scale x y rotate").
struct SvgFile {
  Drawing drawing;
  double mm_per_unit = 0.0;
  std::optional<Placement> placement;
};
SvgFile read_svg_file(const std::string& path);
SvgFile parse_svg_file(std::string_view text, const std::string& name);

// The file's drawing in its source frame: taken off the page when it records a placement.
Drawing source_drawing(const SvgFile& file);

}  // namespace scribble
