// The Python layer's pieces: keyword arguments into the library's options, numpy arrays into
// its value types and back, library calls with the GIL released and Ctrl-C as cancellation.
// Only this folder sees pybind11; the library stays behind its public headers.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scribble/drawing.hpp"
#include "scribble/error.hpp"
#include "scribble/image.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/plot.hpp"
#include "scribble/progress.hpp"
#include "scribble/write.hpp"

namespace scribble::python {

namespace py = pybind11;

// ---- keyword arguments (keywords.cpp) -----------------------------------------------------

// The keyword groups; each function takes some of them (render() all but the writers').
enum Group : unsigned {
  kPreprocess = 1u << 0,    // contrast, exponent
  kStipple = 1u << 1,       // points, method, iterations, seed, threads
  kTour = 1u << 2,          // time, kicks, seed
  kInk = 1u << 3,           // line_width, compensate
  kCalibrate = 1u << 4,     // calibrate
  kPlot = 1u << 5,          // page, landscape, margin, align, rotate, width, pen_width, ...
  kWrite = 1u << 6,         // layer_split_length, dpi, gcode_*
  kProgress = 1u << 7,      // progress
  kStyle = 1u << 8,         // style
  kPreprocessOn = 1u << 9,  // preprocess (True, False, None: the style's default)
  kTargetInk = 1u << 10,    // ink: connect()'s equal-ink target
  kTone = 1u << 11,         // tone_space
};

// What each function takes.
constexpr unsigned kRenderKeywords = kStyle | kPreprocessOn | kPreprocess | kStipple | kTour |
                                     kInk | kCalibrate | kPlot | kWrite | kProgress | kTone;
constexpr unsigned kPreprocessKeywords = kPreprocess | kTone;
constexpr unsigned kStippleKeywords = kPreprocessOn | kPreprocess | kStipple | kProgress | kTone;
constexpr unsigned kConnectKeywords = kStyle | kTour | kInk | kTargetInk | kProgress;
constexpr unsigned kTspKeywords = kTour | kProgress;
constexpr unsigned kSaveKeywords = kPlot | kWrite;  // Drawing.save(), stats(), to_svg()

// The keywords of `groups`, in the table's order.
std::vector<std::string_view> keywords_of(unsigned groups);

// The page, pen and writer keywords as given, resolved into options for each save: they are
// kept with a Drawing and overridden by the keywords of save().
struct PlotArgs {
  std::string page;  // empty: no page
  bool landscape = false;
  Margins margin;
  std::string align = "centre";
  int rotate = 0;
  PlotOptions plot;    // without its page (plot_options() adds it)
  WriteOptions write;  // layer_split_length in mm
  double dpi = 0.0;    // PNG preview; 0: 150 on a page, else one pixel per drawing unit
  std::string gcode_dialect = "grbl-z";
  std::optional<std::string> gcode_pen_up, gcode_pen_down;
  std::optional<double> gcode_dwell, gcode_feed, gcode_travel_feed;
  std::optional<std::string> gcode_origin, gcode_mirror;
  std::optional<Point> gcode_park;
};

// Everything one call's keywords set.
struct Args {
  RenderOptions render;  // render() uses it all; stipple(), connect() and tsp() their stage's
  PlotArgs plot;
  py::object progress = py::none();
};

// Sets `args` from `kwargs`, accepting the keywords of `groups` only: any other is a TypeError
// naming the closest accepted keyword; a value of the wrong type a TypeError, a bad value a
// ValueError (OptionError), both naming the keyword.
void parse_keywords(const py::kwargs& kwargs, unsigned groups, Args& args);

// The plot stage's options for writing `format` (page parsed, G-code feeds as the time
// estimate's speeds, as the CLI does) and the writers' options; both validated.
PlotOptions plot_options(const PlotArgs& args, Format format);
WriteOptions write_options(const PlotArgs& args);

// The keyword that sets an OptionError's field ("max_iterations" -> "iterations"), or the field.
std::string_view keyword_for_field(std::string_view field);

// ---- conversions and calls (convert.cpp) ---------------------------------------------------

// A path (str or os.PathLike) is loaded; a 2-D (H, W) or 3-D (H, W, 1..4) uint8 or float
// array (values 0..255 or 0..1) is converted as the decoders convert pixels.
Image to_image(const py::handle& image);
// A (n, 2) array-like of coordinates.
std::vector<Point> to_points(const py::handle& points);
py::array_t<double> from_points(const std::vector<Point>& points);
// A row-major W x H raster as an (H, W) array.
py::array_t<double> from_raster(const std::vector<double>& values, int width, int height);

// Runs `work(progress)` with the GIL released. The callback it gets takes the GIL briefly at
// each report: it calls the Python `progress` (when set) with a dict of the report and checks
// for signals; a signal's exception (KeyboardInterrupt for Ctrl-C) or the callback's own, or
// the callback returning False, cancels the library call, and is raised here (False raises
// scribble.Cancelled).
template <class Work>
auto call_released(const py::object& progress, Work&& work);

// Registers scribble.Error and scribble.Cancelled on `m` and translates the library's errors:
// OptionError to ValueError naming the keyword, Cancelled to scribble.Cancelled, the rest to
// scribble.Error.
void register_errors(py::module_& m);

// ---- the Drawing class (drawing.cpp) --------------------------------------------------------

// A drawing in the source frame (input pixels) with what made it: the render's reports and the
// page and pen keywords it was given, which save() and stats() use unless overridden.
struct PyDrawing {
  Drawing drawing;
  PlotArgs plot;
  int points = 0;  // stipples behind it (0: unknown; evaluate() then counts vertices)
  std::optional<InkReport> ink;
  double image_ink = 0.0;
  std::string style;
  std::optional<PlotResult> plotted;    // plot(drawing, plot) when the render made it
  std::optional<ToneSpace> tone_space;  // the render's: saved SVGs record it, evaluate() uses it
};

void define_drawing(py::module_& m);

// ---- implementation of call_released --------------------------------------------------------

// The state one library call's progress callback shares with the caller.
class CallState {
 public:
  explicit CallState(py::object progress) : progress_(std::move(progress)) {}
  // The callback's body; takes the GIL. False cancels.
  bool report(const Progress& p);
  // After Cancelled: raises what caused it. REQUIRES: the GIL held.
  [[noreturn]] void raise();

 private:
  py::object progress_;
  std::optional<py::error_already_set> error_;  // a signal's or the callback's exception
};

template <class Work>
auto call_released(const py::object& progress, Work&& work) {
  auto state = std::make_shared<CallState>(progress);
  const ProgressCallback callback = [state](const Progress& p) { return state->report(p); };
  try {
    py::gil_scoped_release release;
    return work(callback);
  } catch (const Cancelled&) {
    state->raise();
  }
}

}  // namespace scribble::python
