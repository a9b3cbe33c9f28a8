// scribble.Drawing: a drawing in its source frame, its plot statistics, and writing it through
// the library's plot stage and writers, as the CLI writes it.
#include "binding.hpp"

namespace scribble::python {
namespace {

using namespace pybind11::literals;

std::string fspath(const py::handle& path) {
  return py::str(py::module_::import("os").attr("fspath")(path));
}

py::dict stats_dict(const PlotResult& r) {
  return py::dict(
      "pen_lifts"_a = r.after.strokes, "pen_lifts_lower_bound"_a = r.after.stroke_lower_bound,
      "pen_lifts_before"_a = r.before.strokes, "drawn_mm"_a = r.after.drawn_length,
      "travel_mm"_a = r.after.travel_length, "travel_mm_before"_a = r.before.travel_length,
      "vertices"_a = r.after.vertices, "segments"_a = r.after.segments, "seconds"_a = r.seconds,
      "width_mm"_a = r.width_mm);
}

// The plot stage for `format` with the drawing's keywords overridden by `kwargs`; the render's
// own result when nothing differs.
struct Plotted {
  PlotResult result;
  PlotArgs args;
};
Plotted plotted(const PyDrawing& d, const py::kwargs& kwargs, Format format) {
  Args args;
  args.plot = d.plot;
  parse_keywords(kwargs, kSaveKeywords, args);
  const PlotOptions po = plot_options(args.plot, format);
  write_options(args.plot);  // checked before the work
  if (d.plotted && kwargs.empty() && format != Format::kGcode) return {*d.plotted, args.plot};
  PlotResult r =
      call_released(py::none(), [&](const ProgressCallback&) { return plot(d.drawing, po); });
  r.tone_space = d.tone_space;
  return {std::move(r), args.plot};
}

PyDrawing make_drawing(double width, double height, const py::iterable& lines,
                       const py::object& dots, double line_width, double dot_diameter,
                       const py::object& closed) {
  PyDrawing d;
  d.drawing.width = width;
  d.drawing.height = height;
  d.drawing.line_width = line_width;
  d.drawing.dot_diameter = dot_diameter;
  for (const py::handle& line : lines) d.drawing.lines.push_back({to_points(line), false});
  if (!dots.is_none()) d.drawing.dots = to_points(dots);
  if (py::isinstance<py::bool_>(closed)) {
    for (Polyline& l : d.drawing.lines) l.closed = closed.cast<bool>();
  } else {
    const auto flags = closed.cast<std::vector<bool>>();
    if (flags.size() != d.drawing.lines.size()) {
      throw py::value_error("closed: expected one flag per line");
    }
    for (std::size_t i = 0; i < flags.size(); ++i) d.drawing.lines[i].closed = flags[i];
  }
  return d;
}

// A size of the drawing, settable: the plot stage then runs again.
template <double Drawing::*member>
void def_size(py::class_<PyDrawing>& c, const char* name, const char* doc) {
  c.def_property(
      name, [](const PyDrawing& d) { return d.drawing.*member; },
      [](PyDrawing& d, double size) {
        d.drawing.*member = size;
        d.plotted.reset();
      },
      doc);
}

std::string repr(const PyDrawing& d) {
  char text[256];
  std::snprintf(text, sizeof text,
                "<scribble.Drawing %s%s%g x %g, %zu lines, %zu segments, %zu dots, line width "
                "%.4g>",
                d.style.c_str(), d.style.empty() ? "" : ", ", d.drawing.width, d.drawing.height,
                d.drawing.lines.size(), segment_count(d.drawing), d.drawing.dots.size(),
                d.drawing.line_width);
  return text;
}

}  // namespace

void define_drawing(py::module_& m) {
  py::class_<PyDrawing> c(m, "Drawing", R"(Line art over a width x height frame in source pixels.

Made by render() and connect(), or from your own lines. Lines are stroked with line_width
(round caps and joins), dots are discs of dot_diameter. save() and to_svg() place it on a page
and order its strokes for the plotter (the library's plot stage), as the CLI does; the page and
pen keywords given to render() are kept and can be overridden there.)");
  def_size<&Drawing::line_width>(c, "line_width",
                                 "Stroke width (pixels): equal ink after render().");
  def_size<&Drawing::dot_diameter>(c, "dot_diameter", "Dot diameter (pixels).");
  c.def(py::init(&make_drawing), "width"_a, "height"_a, "lines"_a = py::tuple(),
        "dots"_a = py::none(), "line_width"_a = 1.0, "dot_diameter"_a = 0.0, "closed"_a = false,
        "A drawing of `lines` ((k, 2) arrays) and `dots` ((m, 2) array) over the frame "
        "[0, width] x [0, height]; `closed` is one flag for all lines or one per line.")
      .def_property_readonly(
          "width", [](const PyDrawing& d) { return d.drawing.width; }, "Frame width (pixels).")
      .def_property_readonly(
          "height", [](const PyDrawing& d) { return d.drawing.height; }, "Frame height (pixels).")
      .def_property_readonly(
          "lines",
          [](const PyDrawing& d) {
            py::list out;
            for (const Polyline& l : d.drawing.lines) out.append(from_points(l.points));
            return out;
          },
          "The polylines, each a (k, 2) float64 array (a copy).")
      .def_property_readonly(
          "closed",
          [](const PyDrawing& d) {
            py::list out;
            for (const Polyline& l : d.drawing.lines) out.append(l.closed);
            return out;
          },
          "One flag per line: its last point joins its first.")
      .def_property_readonly(
          "dots", [](const PyDrawing& d) { return from_points(d.drawing.dots); },
          "Dot centres, an (m, 2) float64 array.")
      .def_property_readonly(
          "style", [](const PyDrawing& d) { return d.style; }, "The style that drew it, or ''.")
      .def_property_readonly(
          "points", [](const PyDrawing& d) { return d.points; },
          "Stipples (or rectangles) behind it; 0 when unknown.")
      .def_property_readonly(
          "ink",
          [](const PyDrawing& d) -> py::object {
            if (!d.ink) return py::none();
            const InkReport& r = *d.ink;
            return py::dict("ratio"_a = r.measured_ratio, "nominal_ratio"_a = r.nominal_ratio,
                            "width"_a = r.width, "nominal_width"_a = r.nominal_width,
                            "length"_a = r.length, "segments"_a = r.segments,
                            "image_ink"_a = d.image_ink);
          },
          "Equal ink: the drawing's measured coverage over the image's ink (ratio), the width "
          "chosen, its nominal value and the stroked length (pixels); None when not set by "
          "render() or connect(ink=...).")
      .def(
          "stats",
          [](const PyDrawing& d, const py::kwargs& kwargs) {
            return stats_dict(plotted(d, kwargs, Format::kSvg).result);
          },
          "Plot statistics as the plotter draws it (page and pen keywords as save()): pen lifts "
          "(and their lower bound, and before optimising), drawn and pen-up travel length (mm), "
          "vertices, segments, and the plot-time estimate (seconds).")
      .def(
          "save",
          [](const PyDrawing& d, const py::object& path, const std::optional<std::string>& format,
             const py::kwargs& kwargs) {
            const std::string p = fspath(path);
            const Format f = format ? format_for_extension(*format, "format") : format_for_path(p);
            const Plotted r = plotted(d, kwargs, f);
            const WriteOptions wo = plot_write_options(r.result, write_options(r.args), r.args.dpi);
            call_released(py::none(), [&](const ProgressCallback&) {
              write_drawing(r.result.drawing, p, f, wo);
              return 0;
            });
            return stats_dict(r.result);
          },
          "path"_a, "format"_a = py::none(),
          "Writes the drawing (SVG, EPS, PDF, PNG, HPGL or G-code by the extension, or "
          "`format`) through the plot stage, with page, pen and writer keywords as the CLI's "
          "flags (page='a4', pen_width='0.3mm', margin, landscape, layer_split_length, "
          "gcode_dialect, dpi, ...). Returns the plot statistics.")
      .def(
          "to_svg",
          [](const PyDrawing& d, const py::kwargs& kwargs) {
            const Plotted r = plotted(d, kwargs, Format::kSvg);
            const WriteOptions wo = plot_write_options(r.result, write_options(r.args), r.args.dpi);
            return encode_drawing(r.result.drawing, Format::kSvg, wo);
          },
          "The SVG save() would write, as text (same keywords).")
      .def(
          "plotted",
          [](const PyDrawing& d, const py::kwargs& kwargs) {
            const Plotted r = plotted(d, kwargs, Format::kSvg);
            PyDrawing out;
            out.drawing = r.result.drawing;
            out.plot.plot.width_mm = r.result.width_mm;  // saved again at the same size
            out.style = d.style;
            out.points = d.points;
            return out;
          },
          "The drawing as the plotter draws it (same keywords as save()): on the page in mm "
          "(origin its top-left corner) or in its own units without a page, strokes merged "
          "and ordered, dots as pen strokes with a pen; for vpype and other tools that take "
          "physical coordinates.")
      .def("__repr__", &repr);
}

}  // namespace scribble::python
