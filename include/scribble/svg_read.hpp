// Reading drawings back: the SVGs scribble writes (for evaluate, stats and the round-trip tests).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scribble/density.hpp"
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
// All strokes must share one width and all dots one diameter (Drawing has one pen; by colour,
// read_svg_inks, per colour). Anything
// else (curves, arcs, <use>, <image>, dark rects, malformed XML or numbers, files over 64 MiB,
// over 16 M vertices) throws Error(path, "line N: reason"). Never crashes; memory is bounded
// by a small multiple of the file size.
Drawing read_svg_drawing(const std::string& path);
// The same for SVG text in memory; `name` is used in error messages.
Drawing parse_svg_drawing(std::string_view text, const std::string& name);

// The drawing and its physical scale: millimetres per user unit when the root's width has a
// unit (mm cm in pt pc px, px = 1/96 in), else 0. Page plots record where the source image lies
// on the page (the root's data-scribble-placement="W H scale x y rotate"); renders record the
// tone space their darkness was drawn in (data-scribble-tone-space="pixel|linear").
struct SvgInk {
  std::string paint;  // as written, lower case without spaces ("#00a0e0", "black")
  Drawing drawing;    // its strokes and dots
};
struct SvgFile {
  Drawing drawing;
  std::vector<SvgInk> inks;  // read_svg_inks only (`drawing` is then the frame)
  double mm_per_unit = 0.0;
  std::optional<Placement> placement;
  std::optional<ToneSpace> tone_space;
};
SvgFile read_svg_file(const std::string& path);
SvgFile parse_svg_file(std::string_view text, const std::string& name);
// A file of several pens (a colour render's layers): its drawables grouped by colour (a
// stroke's paint, a dot's fill; unset = black), each colour with one width and one dot
// diameter of its own, in the order first drawn, at most kMaxInks; `drawing` has the frame
// only (width, height; no strokes or dots).
SvgFile read_svg_inks(const std::string& path);
SvgFile parse_svg_inks(std::string_view text, const std::string& name);
constexpr int kMaxInks = 64;

// The file's drawing in its source frame: taken off the page when it records a placement.
Drawing source_drawing(const SvgFile& file);
// `drawing` (one of its inks) in the file's source frame.
Drawing source_drawing(const SvgFile& file, const Drawing& drawing);

}  // namespace scribble
