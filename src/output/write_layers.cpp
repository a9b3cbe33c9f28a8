// Several pens in one file: SVG layers with the pens' colours, HPGL/G-code with a pen change per
// layer, and PDF/PNG previews composited the way inks overprint on paper (multiply model).
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/output_file.hpp"
#include "output/cairo_paint.hpp"
#include "output/encode.hpp"
#include "scribble/error.hpp"
#include "scribble/write.hpp"

namespace scribble {
namespace {

constexpr double kPointsPerMm = 72.0 / 25.4;

// Checked before any bytes are made: the layers share one valid frame.
const Drawing& check_layers(const std::vector<InkLayer>& layers, Format format,
                            const WriteOptions& o, const std::string& name) {
  o.validate();
  if (layers.empty()) throw Error(name, "no pen layers to write");
  if (format == Format::kEps) {
    throw Error(name, "EPS holds one pen; write colour as SVG, PDF, PNG, HPGL or G-code");
  }
  const Drawing& frame = layers.front().drawing;
  for (const InkLayer& l : layers) {
    detail::check_drawing(l.drawing, name);
    if (l.drawing.width != frame.width || l.drawing.height != frame.height) {
      throw Error(name, "the pens' layers have different frames");
    }
  }
  return frame;
}

// What a plotter draws for one pen: its strokes, its dots as taps (pen down and up in place).
Drawing plotter_strokes(const Drawing& d) {
  Drawing out = d;
  out.dots.clear();
  for (const Point& p : d.dots) out.lines.push_back(Polyline{{p, p}, false});
  return out;
}

std::vector<Drawing> pen_layers(const std::vector<InkLayer>& layers, const WriteOptions& o) {
  std::vector<Drawing> out;
  for (const InkLayer& l : layers) {
    for (Drawing& part : split_layers(plotter_strokes(l.drawing), o.layer_split_length)) {
      out.push_back(std::move(part));
    }
  }
  return out;
}

// Each pen painted opaque in a group (its own overlaps count once), the group multiplied onto
// the page: PDF's Multiply blend mode is the multiply model in the viewer's colour space.
std::string pdf(const std::vector<InkLayer>& layers, const WriteOptions& o) {
  const Drawing& frame = layers.front().drawing;
  const double scale = detail::width_mm(frame, o) * kPointsPerMm / frame.width;
  return detail::pdf_document(frame.width * scale, frame.height * scale, scale, [&](cairo_t* c) {
    for (const InkLayer& l : layers) {
      cairo_push_group(c);
      cairo_set_source_rgb(c, l.pen.colour.r, l.pen.colour.g, l.pen.colour.b);
      detail::paint_drawing(c, l.drawing);
      cairo_pop_group_to_source(c);
      cairo_set_operator(c, CAIRO_OPERATOR_MULTIPLY);
      cairo_paint(c);
      cairo_set_operator(c, CAIRO_OPERATOR_OVER);
    }
  });
}

std::string encode(const std::vector<InkLayer>& layers, Format format, const WriteOptions& o) {
  const Drawing& frame = layers.front().drawing;
  switch (format) {
    case Format::kSvg: {
      std::vector<detail::SvgPen> pens;
      for (const InkLayer& l : layers) {
        pens.push_back(
            {&l.drawing, l.pen.name, l.pen.name + " dots", hex_colour(l.pen.colour), true});
      }
      return detail::svg_document(frame, pens, o);
    }
    case Format::kPdf:
      return pdf(layers, o);
    case Format::kHpgl:
      return detail::hpgl_document(frame, pen_layers(layers, o), {}, o);
    case Format::kGcode: {
      Drawing no_dots = frame;
      no_dots.dots.clear();
      return detail::encode_gcode(no_dots, detail::width_mm(frame, o) / frame.width,
                                  pen_layers(layers, o), o.gcode);
    }
    case Format::kEps:
    case Format::kPng:
      break;
  }
  throw Error("png", "PNG is not a vector format");
}

}  // namespace

ColourRaster composite(const std::vector<InkLayer>& layers, const RasterOptions& raster) {
  ColourRaster out;
  for (const InkLayer& l : layers) {
    const Coverage cov = rasterize(l.drawing, raster);
    out.ink.push_back(cov.total());
    if (out.rgb.empty()) {
      out.width = cov.width;
      out.height = cov.height;
      out.rgb.assign(3 * cov.ink.size(), 1.0f);
    }
    const std::array<double, 3> a = absorption(l.pen.colour);
    for (std::size_t i = 0; i < cov.ink.size(); ++i) {
      const double c = std::clamp(static_cast<double>(cov.ink[i]), 0.0, 1.0);
      for (int ch = 0; ch < 3; ++ch) out.rgb[3 * i + ch] *= static_cast<float>(1.0 - c * a[ch]);
    }
  }
  return out;
}

std::string encode_layers(const std::vector<InkLayer>& layers, Format format,
                          const WriteOptions& o) {
  const std::string name = format == Format::kPng ? "png" : "drawing";
  check_layers(layers, format, o, name);
  return encode(layers, format, o);
}

void write_layers(const std::vector<InkLayer>& layers, const std::string& path, Format format,
                  const WriteOptions& o) {
  check_layers(layers, format, o, path);
  if (format != Format::kPng) return detail::write_output(path, encode(layers, format, o));
  RasterOptions ro;
  ro.scale = o.png_scale;
  const ColourRaster c = composite(layers, ro);
  std::vector<std::uint8_t> rgb(c.rgb.size());
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    const double v = linear_to_srgb(std::clamp(static_cast<double>(c.rgb[i]), 0.0, 1.0));
    rgb[i] = static_cast<std::uint8_t>(std::lround(255.0 * v));
  }
  write_rgb_png(rgb, c.width, c.height, path);
}

}  // namespace scribble
