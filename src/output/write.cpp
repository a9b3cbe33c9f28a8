// Output backends as a table keyed by format (potrace's backend_* idea): SVG and EPS are
// written by hand, PDF through Cairo, PNG through the coverage rasteriser.
#include "scribble/write.hpp"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "core/output_file.hpp"
#include "output/cairo_paint.hpp"
#include "output/encode.hpp"
#include "output/number_format.hpp"
#include "scribble/error.hpp"
#include "scribble/image.hpp"
#include "scribble/limits.hpp"
#include "scribble/plot.hpp"
#include "scribble/raster.hpp"

namespace scribble {
namespace {

using detail::append_number;
using detail::append_point;

constexpr double kDefaultMmPerPixel = 0.25;
constexpr double kPointsPerMm = 72.0 / 25.4;

double width_mm_of(const Drawing& d, const WriteOptions& o) {
  return o.width_mm > 0 ? o.width_mm : d.width * kDefaultMmPerPixel;
}

// Decimals enough for ~1/100 pixel on images up to a few thousand pixels, fewer on huge ones.
int decimals_for(const Drawing& d) { return std::max(d.width, d.height) > 20000 ? 1 : 2; }

void append_path_data(std::string& s, const std::vector<Polyline>& lines, int dec) {
  for (const Polyline& line : lines) {
    if (line.points.empty()) continue;
    s += 'M';
    append_point(s, line.points[0], dec);
    // A tap (a pen dot): one point, or a stroke that never leaves its first point.
    if (is_tap(line)) {
      s += "h0";
      continue;
    }
    for (std::size_t i = 1; i < line.points.size(); ++i) {
      s += i == 1 ? 'L' : ' ';
      append_point(s, line.points[i], dec);
    }
    if (line.closed) s += 'Z';
  }
}

}  // namespace

namespace detail {

std::string svg_document(const Drawing& d, const std::vector<SvgPen>& pens, const WriteOptions& o) {
  const double wmm = width_mm_of(d, o);
  const double hmm = d.width > 0 ? wmm * d.height / d.width : 0.0;
  const int dec = decimals_for(d);
  std::string s;
  std::size_t size = 256;
  for (const SvgPen& pen : pens) {
    const Drawing& p = *pen.drawing;
    size += 16 * (segment_count(p) + p.lines.size() + 3 * p.dots.size()) + 256;
  }
  s.reserve(size);
  const LengthUnitInfo& unit = unit_info(o.svg_unit);
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" "
       "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" width=\"";
  append_number(s, wmm / unit.mm, 3);
  s += std::string(unit.name) + "\" height=\"";
  append_number(s, hmm / unit.mm, 3);
  s += std::string(unit.name) + "\" viewBox=\"0 0 ";
  append_number(s, d.width, 6);
  s += ' ';
  append_number(s, d.height, 6);
  s += '"';
  if (o.placement) {
    const Placement& p = *o.placement;
    s += " data-scribble-placement=\"";
    for (double v : {p.source_width, p.source_height, p.scale, p.x, p.y}) {
      append_number(s, v, 8);
      s += ' ';
    }
    s += std::to_string(p.rotate) + '"';
  }
  if (o.tone_space)
    s += " data-scribble-tone-space=\"" + std::string(tone_space_name(*o.tone_space)) + '"';
  s += ">\n";
  // One numbered Inkscape layer (one pen) per group, all its strokes in one <path>.
  int number = 0;
  auto open_layer = [&](const std::string& name, const SvgPen& pen) {
    ++number;
    s += "<g inkscape:groupmode=\"layer\" id=\"layer" + std::to_string(number) +
         "\" inkscape:label=\"" + std::to_string(number) + " " + name + "\"";
    if (pen.multiply) s += " style=\"mix-blend-mode:multiply\"";
  };
  for (const SvgPen& pen : pens) {
    const Drawing& p = *pen.drawing;
    for (const Drawing& layer : split_layers(p, o.layer_split_length)) {
      if (layer.lines.empty()) continue;
      open_layer(pen.name, pen);
      s += ">\n<path fill=\"none\" stroke=\"" + pen.colour + "\" stroke-width=\"";
      append_number(s, p.line_width, 6);
      s += "\" stroke-linecap=\"round\" stroke-linejoin=\"round\" d=\"";
      append_path_data(s, layer.lines, dec);
      s += "\"/>\n</g>\n";
    }
    if (p.dots.empty()) continue;
    open_layer(pen.dots_name, pen);
    s += " fill=\"" + pen.colour + "\" stroke=\"none\">\n";
    for (const Point& q : p.dots) {
      s += "<circle cx=\"";
      append_number(s, q.x, dec);
      s += "\" cy=\"";
      append_number(s, q.y, dec);
      s += "\" r=\"";
      append_number(s, p.dot_diameter / 2.0, 4);
      s += "\"/>\n";
    }
    s += "</g>\n";
  }
  s += "</svg>\n";
  return s;
}

// HPGL (plotter units of 0.025 mm, y up): PU/PD per stroke, SP<k> per layer, then `dots`.
std::string hpgl_document(const Drawing& d, const std::vector<Drawing>& layers,
                          const std::vector<Point>& dots, const WriteOptions& o) {
  const double mm = width_mm_of(d, o) / d.width;
  auto unit = [&](double v) {
    const double u = std::round(v * mm * 40.0);
    // HP-GL/2's coordinate range; also keeps the conversion to an integer defined.
    if (!(std::abs(u) <= 0x1p30)) throw Error("hpgl", "a coordinate is beyond the plotter's range");
    return std::to_string(static_cast<long>(u));
  };
  std::string s = "IN;\n";
  for (std::size_t k = 0; k < layers.size(); ++k) {
    s += "SP" + std::to_string(k + 1) + ";\n";
    for (const Polyline& l : layers[k].lines) {
      if (l.points.empty()) continue;
      s += "PU" + unit(l.points[0].x) + "," + unit(d.height - l.points[0].y) + ";PD";
      const std::size_t n = l.points.size();
      for (std::size_t i = 1; i < n + (l.closed ? 1 : 0) || (n == 1 && i == 1); ++i) {
        const Point& p = l.points[i % n];
        if (i > 1) s += ',';
        s += unit(p.x) + "," + unit(d.height - p.y);
      }
      s += ";\n";
    }
  }
  for (const Point& p : dots) {
    s += "PU" + unit(p.x) + "," + unit(d.height - p.y) + ";PD;\n";
  }
  s += "PU;SP0;\n";
  return s;
}

double width_mm(const Drawing& d, const WriteOptions& o) { return width_mm_of(d, o); }

}  // namespace detail

namespace {

std::string svg(const Drawing& d, const WriteOptions& o) {
  return detail::svg_document(d, {{&d, o.pen_name, "dots", "black", false}}, o);
}

std::string hpgl(const Drawing& d, const WriteOptions& o) {
  return detail::hpgl_document(d, split_layers(d, o.layer_split_length), d.dots, o);
}

std::string gcode(const Drawing& d, const WriteOptions& o) {
  return detail::encode_gcode(d, width_mm_of(d, o) / d.width, split_layers(d, o.layer_split_length),
                              o.gcode);
}

std::string eps(const Drawing& d, const WriteOptions& o) {
  const bool raw = o.bbox[2] > o.bbox[0] && o.bbox[3] > o.bbox[1];
  std::string s = "%!PS-Adobe-3.0 EPSF-3.0\n%%Creator: scribble\n%%BoundingBox: ";
  double scale = 1.0;
  if (raw) {
    for (int k = 0; k < 4; ++k) {
      append_number(s, k < 2 ? std::floor(o.bbox[k]) : std::ceil(o.bbox[k]), 0);
      s += k < 3 ? " " : "\n";
    }
  } else {
    scale = width_mm_of(d, o) * kPointsPerMm / d.width;
    s += "0 0 ";
    append_number(s, std::ceil(d.width * scale), 0);
    s += ' ';
    append_number(s, std::ceil(d.height * scale), 0);
    s += '\n';
  }
  s += "%%EndComments\n";
  s += "/m {moveto} bind def /l {lineto} bind def\n";
  s += "/e {moveto lineto stroke} bind def\n";
  // Drawing units are y down: flip so the picture is upright on the page. With a bounding box
  // the units stay unscaled and y is mirrored inside the box (y' = y_bottom + y_top - y).
  s += "0 ";
  append_number(s, raw ? o.bbox[1] + o.bbox[3] : d.height * scale, 4);
  s += " translate ";
  append_number(s, scale, 8);
  s += " dup neg scale\n";
  s += "1 setlinecap 1 setlinejoin ";
  append_number(s, d.line_width, 6);
  s += " setlinewidth 0 setgray\n";
  const int dec = decimals_for(d);
  for (const Polyline& line : d.lines) {
    if (line.points.empty()) continue;
    if (line.points.size() == 2 && !line.closed) {
      for (int k = 1; k >= 0; --k) {  // "x1 y1 x0 y0 e" as the appendix program writes
        append_point(s, line.points[k], dec);
        s += ' ';
      }
      s += "e\n";
      continue;
    }
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      append_point(s, line.points[i], dec);
      s += i == 0 ? " m\n" : " l\n";
    }
    if (line.points.size() == 1) s += "0 0 rlineto\n";
    s += line.closed ? "closepath stroke\n" : "stroke\n";
  }
  for (const Point& p : d.dots) {
    append_point(s, p, dec);
    s += ' ';
    append_number(s, d.dot_diameter / 2.0, 4);
    s += " 0 360 arc fill\n";
  }
  s += "showpage\n%%EOF\n";
  return s;
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string pdf(const Drawing& d, const WriteOptions& o) {
  const double scale = width_mm_of(d, o) * kPointsPerMm / d.width;
  return detail::pdf_document(d.width * scale, d.height * scale, scale, [&](cairo_t* c) {
    cairo_set_source_rgb(c, 0, 0, 0);
    detail::paint_drawing(c, d);
  });
}

}  // namespace

std::string detail::pdf_document(double width_pt, double height_pt, double scale,
                                 const std::function<void(cairo_t*)>& paint) {
  std::string bytes;
  {
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
        cairo_pdf_surface_create_for_stream(append_to_string, &bytes, width_pt, height_pt),
        cairo_surface_destroy);
    // Same input, same bytes: no creation date (Cairo drops a date it cannot parse).
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "");
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()),
                                                          cairo_destroy);
    cairo_t* c = cr.get();
    cairo_scale(c, scale, scale);
    paint(c);
    cairo_show_page(c);
    cr.reset();
    cairo_surface_finish(surface.get());
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      throw Error("pdf", cairo_status_to_string(cairo_surface_status(surface.get())));
    }
  }
  return bytes;
}

namespace {

void png(const Drawing& d, const std::string& path, const WriteOptions& o) {
  RasterOptions ro;
  ro.scale = o.png_scale;
  const Coverage cov = rasterize(d, ro);
  std::vector<std::uint8_t> grey(cov.ink.size());
  for (std::size_t i = 0; i < grey.size(); ++i) {
    const double v = 255.0 * (1.0 - std::clamp(static_cast<double>(cov.ink[i]), 0.0, 1.0));
    grey[i] = static_cast<std::uint8_t>(std::lround(v));
  }
  write_grey_png(grey, cov.width, cov.height, path);
}

bool finite_in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

namespace detail {

// Non-finite values would reach the file as "inf"/"nan", which no format can hold.
void check_drawing(const Drawing& d, const std::string& path) {
  if (!(d.width > 0) || !(d.height > 0) || !std::isfinite(d.width) || !std::isfinite(d.height)) {
    throw Error(path, "drawing has an empty or non-finite frame");
  }
  if (!finite_in(d.line_width, 0.0, HUGE_VAL) || !finite_in(d.dot_diameter, 0.0, HUGE_VAL)) {
    throw Error(path, "line width or dot diameter is not a finite size");
  }
  auto finite = [](const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y); };
  for (const Polyline& l : d.lines) {
    if (!std::all_of(l.points.begin(), l.points.end(), finite)) {
      throw Error(path, "drawing has a non-finite coordinate");
    }
  }
  if (!std::all_of(d.dots.begin(), d.dots.end(), finite)) {
    throw Error(path, "drawing has a non-finite coordinate");
  }
}

}  // namespace detail

namespace {

// Printable, and nothing that XML would read as markup.
bool plain_name(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u >= 0x20 && u != 0x7f && c != '<' && c != '>' && c != '&' && c != '"';
  });
}

}  // namespace

void WriteOptions::validate() const {
  const std::string mm_range =
      " (0.." + std::to_string(static_cast<long>(limits::kMaxPhysicalMm)) + " mm)";
  if (!finite_in(width_mm, 0.0, limits::kMaxPhysicalMm)) {
    throw OptionError("width_mm", "must be a physical width in mm" + mm_range);
  }
  if (!finite_in(layer_split_length, 0.0, HUGE_VAL)) {
    throw OptionError("layer_split_length", "must be a length >= 0");
  }
  if (!(png_scale > 0.0) || !std::isfinite(png_scale)) {
    throw Error("png scale", "must be a positive number");
  }
  for (double b : bbox) {
    if (!finite_in(b, -limits::kMaxCoordinate, limits::kMaxCoordinate)) {
      throw OptionError("bbox", "coordinates must be finite and within +-1e9");
    }
  }
  if (!plain_name(pen_name) || pen_name.size() > 64) {
    throw OptionError("pen_name", "must be at most 64 printable characters without < > & \"");
  }
  gcode.validate();
}

LengthUnit parse_svg_unit(std::string_view text) {
  for (const LengthUnitInfo& u : length_units()) {
    if (text == u.name && u.unit != LengthUnit::kM) return u.unit;
  }
  throw OptionError("svg_unit", "expected mm, cm, in, pt or px, got '" + std::string(text) + "'");
}

Format format_for_extension(const std::string& extension, const std::string& what) {
  std::string ext = extension;
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "svg") return Format::kSvg;
  if (ext == "eps" || ext == "ps") return Format::kEps;
  if (ext == "pdf") return Format::kPdf;
  if (ext == "png") return Format::kPng;
  if (ext == "hpgl" || ext == "plt") return Format::kHpgl;
  if (ext == "gcode" || ext == "nc" || ext == "ngc") return Format::kGcode;
  throw Error(what, "unknown output format (use .svg, .eps, .pdf, .png, .hpgl or .gcode)");
}

std::string extension_of(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

Format format_for_path(const std::string& path) {
  return format_for_extension(extension_of(path), path);
}

namespace detail {

std::string encode_vector(const Drawing& d, Format format, const WriteOptions& o,
                          const std::string& name) {
  o.validate();
  detail::check_drawing(d, name);
  switch (format) {
    case Format::kSvg:
      return svg(d, o);
    case Format::kEps:
      return eps(d, o);
    case Format::kPdf:
      return pdf(d, o);
    case Format::kHpgl:
      return hpgl(d, o);
    case Format::kGcode:
      return gcode(d, o);
    case Format::kPng:
      break;
  }
  throw Error(name, "PNG is not a vector format");
}

}  // namespace detail

void write_drawing(const Drawing& d, const std::string& path, Format format,
                   const WriteOptions& o) {
  if (format != Format::kPng)
    return detail::write_output(path, detail::encode_vector(d, format, o, path));
  o.validate();
  detail::check_drawing(d, path);
  png(d, path, o);
}

void write_drawing(const Drawing& d, const std::string& path, const WriteOptions& o) {
  write_drawing(d, path, format_for_path(path), o);
}

std::string encode_drawing(const Drawing& d, Format format, const WriteOptions& o) {
  return detail::encode_vector(d, format, o, format == Format::kPng ? "png" : "drawing");
}

void check_dpi(double dpi) {
  if (!(dpi >= limits::kMinDpi && dpi <= limits::kMaxDpi)) {
    throw OptionError("dpi", "must be a resolution in pixels per inch, " +
                                 std::to_string(static_cast<int>(limits::kMinDpi)) + ".." +
                                 std::to_string(static_cast<int>(limits::kMaxDpi)));
  }
}

WriteOptions plot_write_options(const PlotResult& plotted, WriteOptions o, double dpi) {
  constexpr double kPagePreviewDpi = 150.0;
  if (dpi != 0.0) check_dpi(dpi);
  o.width_mm = plotted.width_mm;
  o.layer_split_length /= plotted.mm_per_unit;
  o.placement = plotted.placement;
  o.tone_space = plotted.tone_space;
  const double preview_dpi = dpi > 0 ? dpi : plotted.placement ? kPagePreviewDpi : 0.0;
  if (preview_dpi > 0) o.png_scale = preview_dpi / 25.4 * plotted.mm_per_unit;
  return o;
}

}  // namespace scribble
