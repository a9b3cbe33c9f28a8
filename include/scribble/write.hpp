// Writers: a Drawing to SVG, EPS, PDF or PNG. Every file is written atomically.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scribble/colour.hpp"
#include "scribble/drawing.hpp"
#include "scribble/gcode.hpp"
#include "scribble/plot.hpp"
#include "scribble/raster.hpp"
#include "scribble/units.hpp"

namespace scribble {

enum class Format { kSvg, kEps, kPdf, kPng, kHpgl, kGcode };

// Lower-cased extension of the last component of `path`, without the dot ("" when none).
std::string extension_of(const std::string& path);

// By extension (.svg .eps .ps .pdf .png .hpgl .plt .gcode .nc, case-insensitive); throws
// Error(path, ...) otherwise.
Format format_for_path(const std::string& path);
// By extension without the dot ("svg", "EPS", "gcode", ...); throws Error(what, ...) otherwise.
Format format_for_extension(const std::string& extension, const std::string& what);

// An SVG unit for WriteOptions::svg_unit: mm, cm, in, pt or px (CSS has no metre); throws
// OptionError("svg_unit") otherwise.
LengthUnit parse_svg_unit(std::string_view text);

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
  // units) — one numbered layer / pen change each. <= 0: one layer.
  double layer_split_length = 0.0;
  // SVG: layers are labelled "<number> <pen_name>" (vpype and the AxiDraw extension select
  // layers by their number); dots, when there are any, are the last layer, "<number> dots".
  std::string pen_name = "black";
  // SVG: the unit of the root's width and height (px = 1/96 in, for clients that read "mm" as
  // pixels).
  LengthUnit svg_unit = LengthUnit::kMm;
  // SVG: recorded on the root (data-scribble-placement), so a drawing placed on a page can be
  // measured against its source image again (read_svg_file, evaluate).
  std::optional<Placement> placement;
  // SVG: recorded on the root (data-scribble-tone-space="pixel|linear"), so `evaluate` measures
  // the drawing in the tone space it was drawn in.
  std::optional<ToneSpace> tone_space;
  // G-code: dialect, pen commands, feeds, origin. HPGL: 40 plotter units per mm, y up,
  // SP<layer> per layer.
  GcodeOptions gcode;

  // Throws OptionError naming the field unless every value is finite and in range: sizes up
  // to limits::kMaxPhysicalMm, the G-code as GcodeOptions::validate, a pen name of printable
  // text without quotes or markup.
  void validate() const;
};

// Writes `drawing` as `format` to `path` ("-" = stdout). Throws Error before writing anything
// when the options are invalid or the drawing has a non-finite coordinate or size.
void write_drawing(const Drawing& drawing, const std::string& path, Format format,
                   const WriteOptions& options = {});
// Same, format from the extension.
void write_drawing(const Drawing& drawing, const std::string& path,
                   const WriteOptions& options = {});

// The bytes write_drawing writes for a vector format (SVG, EPS, PDF, HPGL, G-code) in memory,
// after the same checks. Throws Error("png", ...) for PNG.
std::string encode_drawing(const Drawing& drawing, Format format, const WriteOptions& options = {});

// One pen's drawing among several in one frame (a colour render's layers).
struct InkLayer {
  Drawing drawing;  // every layer of a file has the same width and height
  Pen pen;
};

// Writes the pens' layers as one file, in order: SVG with one numbered layer per pen ("<k>
// <pen name>", stroke and fill the pen's colour, mix-blend-mode: multiply so screens show the
// overprint), PDF and PNG composited with the multiply model (each pen's coverage c filters
// the light below it by 1 - c (1 - pen colour) in linear light), HPGL and G-code with a pen
// change (SP<k> / park + M0) per layer and each pen's dots drawn as pen taps in its layer.
// WriteOptions::pen_name is not used. Throws Error for EPS, for no layers, for layers of
// different frames, and as write_drawing.
void write_layers(const std::vector<InkLayer>& layers, const std::string& path, Format format,
                  const WriteOptions& options = {});
// The bytes write_layers writes for a vector format; Error("png", ...) for PNG.
std::string encode_layers(const std::vector<InkLayer>& layers, Format format,
                          const WriteOptions& options = {});
// Linear-light RGB reflectance, 3 floats per pixel (1 = paper white).
struct ColourRaster {
  int width = 0, height = 0;
  std::vector<float> rgb;
  std::vector<double> ink;  // per layer: its coverage summed over the grid, pixel^2
};
// The layers rasterised (rasterize() with `raster`, the same grid for every layer) and composited
// under the multiply model: what PNG previews show and colour evaluation measures.
ColourRaster composite(const std::vector<InkLayer>& layers, const RasterOptions& raster);

// Throws OptionError("dpi") unless `dpi` is a PNG resolution in limits::kMinDpi..kMaxDpi pixels
// per inch (front ends check a given --dpi / dpi= with it before any work).
void check_dpi(double dpi);

// `options` completed for writing the plot stage's result: its physical width and placement,
// layer_split_length converted from mm to the plotted drawing's units, and for PNG `dpi`
// pixels per inch (0: 150 on a page, else one pixel per drawing unit; otherwise check_dpi).
// How every front end writes what plot() returns.
WriteOptions plot_write_options(const PlotResult& plotted, WriteOptions options, double dpi = 0.0);

}  // namespace scribble
