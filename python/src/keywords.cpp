// Keyword arguments named as the CLI's long options (--pen-width -> pen_width), in one table:
// the keyword, its group, the library field it sets (OptionError names that field, and errors
// name the keyword back) and how it is set. Values are checked by the library's validate().
#include <array>
#include <limits>

#include "binding.hpp"
#include "scribble/gcode.hpp"
#include "scribble/names.hpp"
#include "scribble/stipple.hpp"
#include "scribble/style.hpp"
#include "scribble/units.hpp"

namespace scribble::python {
namespace {

[[noreturn]] void wrong_type(std::string_view key, const char* expected, const py::handle& v) {
  throw py::type_error(std::string(key) + ": expected " + expected + ", got " +
                       std::string(py::str(py::type::of(v).attr("__name__"))));
}

bool is_number(const py::handle& v) {
  return !py::isinstance<py::bool_>(v) &&
         (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v));
}

double number(std::string_view key, const py::handle& v) {
  if (!is_number(v)) wrong_type(key, "a number", v);
  return v.cast<double>();
}

long long integer(std::string_view key, const py::handle& v) {
  if (py::isinstance<py::bool_>(v) || !py::isinstance<py::int_>(v)) wrong_type(key, "an int", v);
  const long long i = PyLong_AsLongLong(v.ptr());
  if (i == -1 && PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error(std::string(key) + ": out of range");
  }
  return i;
}

int small_integer(std::string_view key, const py::handle& v) {
  const long long i = integer(key, v);
  if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max()) {
    throw py::value_error(std::string(key) + ": out of range");
  }
  return static_cast<int>(i);
}

bool boolean(std::string_view key, const py::handle& v) {
  if (!py::isinstance<py::bool_>(v)) wrong_type(key, "True or False", v);
  return v.cast<bool>();
}

std::string text(std::string_view key, const py::handle& v) {
  if (!py::isinstance<py::str>(v)) wrong_type(key, "a str", v);
  return v.cast<std::string>();
}

// A physical length: a number (mm) or text with a unit ("0.3mm", "1cm", "0.5in").
double length_mm(std::string_view key, const py::handle& v, const std::string& field) {
  if (is_number(v)) return v.cast<double>();
  if (!py::isinstance<py::str>(v)) wrong_type(key, "a length (mm, or a str with a unit)", v);
  return parse_length(v.cast<std::string>(), field).mm;
}

// A length that must be positive when given (0 would silently mean "not set").
double positive_mm(std::string_view key, const py::handle& v, const std::string& field) {
  const double mm = length_mm(key, v, field);
  if (!(mm > 0.0)) throw OptionError(field, "must be a positive length");
  return mm;
}

std::uint64_t seed(std::string_view key, const py::handle& v) {
  if (py::isinstance<py::bool_>(v) || !py::isinstance<py::int_>(v)) wrong_type(key, "an int", v);
  const unsigned long long s = PyLong_AsUnsignedLongLong(v.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error(std::string(key) + ": must be an integer 0..18446744073709551615");
  }
  return s;
}

// Margins: one length for every side, or text / a sequence of 1-4 lengths (CSS order).
Margins margins(std::string_view key, const py::handle& v) {
  if (py::isinstance<py::str>(v)) return parse_margins(v.cast<std::string>());
  if (is_number(v)) return parse_margins(std::to_string(v.cast<double>()));
  if (!py::isinstance<py::sequence>(v)) wrong_type(key, "a length or 1 to 4 lengths", v);
  std::string joined;
  for (const py::handle& side : v.cast<py::sequence>()) {
    const double mm = length_mm(key, side, "margin_mm");
    joined += (joined.empty() ? "" : " ") + std::to_string(mm);
  }
  return parse_margins(joined);
}

// Where the pen waits: "X,Y" as the CLI takes it, or a pair of lengths.
Point park(std::string_view key, const py::handle& v) {
  if (py::isinstance<py::str>(v)) return parse_park(v.cast<std::string>());
  if (!py::isinstance<py::sequence>(v) || py::len(v) != 2) wrong_type(key, "\"X,Y\" or (x, y)", v);
  const auto xy = v.cast<py::sequence>();
  return {length_mm(key, xy[0], "gcode.park"), length_mm(key, xy[1], "gcode.park")};
}

struct Keyword {
  std::string_view name;
  unsigned group;
  std::string_view field;  // the library's name for it (OptionError::field)
  void (*set)(Args&, std::string_view, const py::handle&);
};

// clang-format off
constexpr std::array<Keyword, 47> kKeywords{{
  {"preprocess", kPreprocessOn, "preprocess", [](Args& a, std::string_view k, const py::handle& v) {
     if (!v.is_none()) a.render.preprocess = boolean(k, v); }},
  {"contrast", kPreprocess, "contrast", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.preprocessing.contrast = number(k, v); }},
  {"exponent", kPreprocess, "exponent", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.preprocessing.exponent = number(k, v); }},
  {"points", kStipple, "count", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.stipple.count = small_integer(k, v); }},
  {"method", kStipple, "method", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.stipple.method = parse_stipple_method(text(k, v)); }},
  {"iterations", kStipple, "max_iterations", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.stipple.max_iterations = small_integer(k, v); }},
  {"threads", kStipple, "threads", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.stipple.threads = a.render.connect.tour.threads = small_integer(k, v); }},
  {"seed", kStipple | kTour, "seed", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.stipple.seed = a.render.connect.tour.seed = seed(k, v); }},
  {"time", kTour, "time_limit", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.connect.tour.time_limit = number(k, v); }},
  {"kicks", kTour, "max_kicks", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.connect.tour.max_kicks = integer(k, v); }},
  {"line_width", kInk, "fixed_width", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.ink.fixed_width = number(k, v); }},
  {"compensate", kInk, "compensate", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.ink.compensate = boolean(k, v); }},
  {"calibrate", kCalibrate, "passes", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.calibration.passes = small_integer(k, v); }},
  {"page", kPlot, "page", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.page = v.is_none() ? std::string() : text(k, v); }},
  {"landscape", kPlot, "landscape", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.landscape = boolean(k, v); }},
  {"margin", kPlot, "margin_mm", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.margin = margins(k, v); }},
  {"align", kPlot, "align", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.align = text(k, v); }},
  {"rotate", kPlot, "rotate", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.rotate = small_integer(k, v); }},
  {"width", kPlot, "width_mm", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.plot.width_mm = positive_mm(k, v, "width_mm"); }},
  {"pen_width", kPlot, "pen_width_mm", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.plot.pen_width_mm = v.is_none() ? 0.0 : positive_mm(k, v, "pen_width_mm"); }},
  {"dot_size", kPlot, "dot_size_mm", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.plot.dot_size_mm = positive_mm(k, v, "dot_size_mm"); }},
  {"optimize", kPlot, "optimize", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.plot.optimize = boolean(k, v); }},
  {"pen_circles", kPlot, "pen_dots", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.plot.pen_dots = !boolean(k, v); }},
  {"speed", kPlot, "draw_mm_per_s", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.plot.speeds.draw_mm_per_s = number(k, v); }},
  {"travel_speed", kPlot, "travel_mm_per_s", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.plot.speeds.travel_mm_per_s = number(k, v); }},
  {"pen_lift", kPlot, "seconds_per_lift", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.plot.speeds.seconds_per_lift = number(k, v); }},
  {"layer_split_length", kWrite, "layer_split_length",
   [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.write.layer_split_length = positive_mm(k, v, "layer_split_length"); }},
  {"dpi", kWrite, "dpi", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.dpi = number(k, v); }},
  {"pen_name", kWrite, "pen_name", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.write.pen_name = text(k, v); }},
  {"gcode_dialect", kWrite, "gcode.dialect", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.gcode_dialect = text(k, v); }},
  {"gcode_pen_up", kWrite, "gcode.pen_up", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.gcode_pen_up = text(k, v); }},
  {"gcode_pen_down", kWrite, "gcode.pen_down", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.gcode_pen_down = text(k, v); }},
  {"gcode_dwell", kWrite, "gcode.dwell_s", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.gcode_dwell = number(k, v); }},
  {"gcode_feed", kWrite, "gcode.feed", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.gcode_feed = number(k, v); }},
  {"gcode_travel_feed", kWrite, "gcode.travel_feed",
   [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.gcode_travel_feed = number(k, v); }},
  {"gcode_origin", kWrite, "gcode.origin", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.gcode_origin = text(k, v); }},
  {"gcode_mirror", kWrite, "gcode.mirror", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.gcode_mirror = text(k, v); }},
  {"gcode_park", kWrite, "gcode.park", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.gcode_park = park(k, v); }},
  {"svg_unit", kWrite, "svg_unit", [](Args& a, std::string_view k, const py::handle& v) {
     a.plot.write.svg_unit = parse_svg_unit(text(k, v)); }},
  {"progress", kProgress, "progress", [](Args& a, std::string_view k, const py::handle& v) {
     if (!v.is_none() && !PyCallable_Check(v.ptr())) wrong_type(k, "a callable", v);
     a.progress = py::reinterpret_borrow<py::object>(v); }},
  {"style", kStyle, "style", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.connect.style = parse_style(text(k, v)); }},
  {"ink", kTargetInk, "target_ink", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.ink.target_ink = number(k, v); }},
  {"tone_space", kTone, "tone_space", [](Args& a, std::string_view k, const py::handle& v) {
     a.render.tone_space = parse_tone_space(text(k, v)); }},
  // evaluate()'s own parameters, for its errors
  {"points", 0, "point_count", nullptr},
  {"sigmas", 0, "sigmas", nullptr},
  {"bins", 0, "bins", nullptr},
  {"supersample", 0, "supersample", nullptr},
}};
// clang-format on

GcodeOptions gcode_options(const PlotArgs& a) {
  GcodeOptions g = gcode_dialect(a.gcode_dialect);
  if (a.gcode_pen_up) g.pen_up = *a.gcode_pen_up;
  if (a.gcode_pen_down) g.pen_down = *a.gcode_pen_down;
  if (a.gcode_dwell) g.dwell_s = *a.gcode_dwell;
  if (a.gcode_feed) g.feed = *a.gcode_feed;
  if (a.gcode_travel_feed) g.travel_feed = *a.gcode_travel_feed;
  if (a.gcode_origin) g.origin = parse_corner(*a.gcode_origin);
  if (a.gcode_mirror) parse_mirror(*a.gcode_mirror, g);
  if (a.gcode_park) g.park = *a.gcode_park;
  g.validate();
  return g;
}

}  // namespace

std::vector<std::string_view> keywords_of(unsigned groups) {
  std::vector<std::string_view> names;
  for (const Keyword& k : kKeywords) {
    if (k.group & groups) names.push_back(k.name);
  }
  return names;
}

void parse_keywords(const py::kwargs& kwargs, unsigned groups, Args& args) {
  const std::vector<std::string_view> accepted = keywords_of(groups);
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::str(key);
    const Keyword* found = nullptr;
    for (const Keyword& k : kKeywords) {
      if ((k.group & groups) && k.name == name) found = &k;
    }
    if (!found) {
      const std::string hint = did_you_mean(name, accepted);
      throw py::type_error("unexpected keyword argument '" + name + "'" +
                           (hint.empty() ? "" : ": " + hint));
    }
    found->set(args, found->name, value);
  }
}

PlotOptions plot_options(const PlotArgs& a, Format format) {
  PlotOptions po = a.plot;
  Page page = a.page.empty() ? Page{} : parse_page(a.page, a.landscape);
  parse_align(a.align, page);  // checked with or without a page
  if (!a.page.empty()) {
    page.margin_mm = a.margin;
    page.rotate = a.rotate;
    po.page = page;
  }
  if (format == Format::kGcode) po.speeds = gcode_speeds(gcode_options(a), a.plot.speeds);
  po.validate();
  return po;
}

WriteOptions write_options(const PlotArgs& a) {
  WriteOptions wo = a.write;
  wo.gcode = gcode_options(a);
  wo.validate();
  if (a.dpi != 0.0) check_dpi(a.dpi);  // before any work
  return wo;
}

std::string_view keyword_for_field(std::string_view field) {
  for (const Keyword& k : kKeywords) {
    if (k.field == field) return k.name;
  }
  return field;
}

}  // namespace scribble::python
