// scribble._scribble: the library's stages for Python, numpy in and out. Each function parses
// its keywords into the library's options, calls the library with the GIL released, and
// converts the result; nothing is computed here that the library does not compute for the CLI.
#include <cmath>
#include <string>

#include "binding.hpp"
#include "scribble/connect.hpp"
#include "scribble/density.hpp"
#include "scribble/evaluate.hpp"
#include "scribble/preprocess.hpp"
#include "scribble/stipple.hpp"
#include "scribble/style.hpp"
#include "scribble/svg_read.hpp"
#include "scribble/tsp.hpp"

namespace scribble::python {
namespace {

using namespace pybind11::literals;

PyDrawing render_image(const py::handle& image, const py::kwargs& kwargs) {
  Args args;
  parse_keywords(kwargs, kRenderKeywords, args);  // seed= seeds the stipples and the tour
  RenderOptions& ro = args.render;
  ro.plot = plot_options(args.plot, Format::kSvg);
  write_options(args.plot);  // checked before the work, as the CLI does
  ro.validate();
  const Image img = to_image(image);
  RenderResult r = call_released(args.progress, [&](const ProgressCallback& progress) {
    ro.progress = progress;
    return render(img, ro);
  });
  PyDrawing d;
  d.drawing = std::move(r.drawing);
  d.plot = args.plot;
  d.points = r.count;
  d.ink = r.ink;
  d.image_ink = r.image_ink;
  d.style = std::string(style_name(ro.connect.style));
  d.plotted = std::move(r.plot);
  d.tone_space = r.tone_space;
  return d;
}

py::array_t<double> preprocess_image(const py::handle& image, const py::kwargs& kwargs) {
  Args args;
  parse_keywords(kwargs, kPreprocessKeywords, args);
  args.render.preprocessing.validate();
  const Image img = to_image(image);
  const DensityMap p = call_released(py::none(), [&](const ProgressCallback&) {
    return preprocess(darkness(img, args.render.tone_space), args.render.preprocessing);
  });
  return from_raster(p.values(), p.width(), p.height());
}

py::array_t<double> darkness_of(const py::handle& image, const std::string& tone_space) {
  const DensityMap d = darkness(to_image(image), parse_tone_space(tone_space));
  return from_raster(d.values(), d.width(), d.height());
}

py::array_t<double> stipple_image(const py::handle& image, const py::kwargs& kwargs) {
  Args args;
  args.render.stipple = StippleOptions{};  // the stipple command's defaults, not render's
  parse_keywords(kwargs, kStippleKeywords, args);
  StippleOptions& so = args.render.stipple;
  so.validate();
  args.render.preprocessing.validate();
  const bool pre = args.render.preprocess.value_or(false);  // as the CLI: off for stipples
  const Image img = to_image(image);
  const StippleResult r = call_released(args.progress, [&](const ProgressCallback& progress) {
    const DensityMap original = darkness(img, args.render.tone_space);
    so.progress = progress;
    return stipple(pre ? preprocess(original, args.render.preprocessing) : original, so);
  });
  return from_points(r.points);
}

PyDrawing connect_points(const py::handle& points, const py::object& width,
                         const py::object& height, const py::kwargs& kwargs) {
  Args args;
  args.render.connect.style = Style::kDelaunay;  // the connect command's default
  parse_keywords(kwargs, kConnectKeywords, args);
  ConnectOptions& co = args.render.connect;
  co.validate();
  args.render.ink.validate();
  const std::vector<Point> pts = to_points(points);
  // No frame given: the points' extent from the origin, whole pixels (as the CLI).
  double w = 1.0, h = 1.0;
  for (const Point& p : pts) w = std::max(w, std::ceil(p.x)), h = std::max(h, std::ceil(p.y));
  if (!width.is_none()) w = width.cast<double>();
  if (!height.is_none()) h = height.cast<double>();
  if (!(w > 0) || !(h > 0) || !std::isfinite(w) || !std::isfinite(h)) {
    throw py::value_error("width, height: the frame must have a positive, finite size");
  }
  std::size_t outside = 0;
  for (const Point& p : pts) outside += p.x < 0 || p.y < 0 || p.x > w || p.y > h;
  if (outside > 0) {
    throw py::value_error("points: " + std::to_string(outside) + " of " +
                          std::to_string(pts.size()) + " are outside the frame [0, " +
                          std::to_string(w) + "] x [0, " + std::to_string(h) + "]");
  }
  PyDrawing d;
  d.style = std::string(style_name(co.style));
  d.points = static_cast<int>(pts.size());
  InkOptions& io = args.render.ink;
  d.drawing = call_released(args.progress, [&](const ProgressCallback& progress) {
    co.progress = co.tour.progress = progress;
    Drawing out = connect(pts, w, h, co);
    if (io.target_ink > 0) {
      d.ink = apply_equal_ink(out, io);  // with line_width: that width, and its ink reported
    } else if (io.fixed_width > 0) {
      (out.lines.empty() ? out.dot_diameter : out.line_width) = io.fixed_width;  // as the CLI
    }
    return out;
  });
  d.image_ink = io.target_ink;
  return d;
}

py::array_t<std::int64_t> tsp_points(const py::handle& points, const py::kwargs& kwargs) {
  Args args;
  args.render.connect.tour = TourOptions{};  // the tsp command's defaults
  parse_keywords(kwargs, kTspKeywords, args);
  TourOptions& to = args.render.connect.tour;
  to.validate();
  const std::vector<Point> pts = to_points(points);
  const std::vector<int> order = call_released(args.progress, [&](const ProgressCallback& p) {
    to.progress = p;
    return solve_tour(pts, to);
  });
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(order.size()));
  std::copy(order.begin(), order.end(), out.mutable_data());
  return out;
}

py::dict sigma_dict(const SigmaReport& s) {
  const auto bins = static_cast<py::ssize_t>(s.curve.size());
  py::array_t<double> lo(bins), hi(bins), target(bins), rendered(bins);
  py::array_t<std::int64_t> count(bins);
  for (py::ssize_t i = 0; i < bins; ++i) {
    const ToneBin& b = s.curve[static_cast<std::size_t>(i)];
    lo.mutable_at(i) = b.lo, hi.mutable_at(i) = b.hi;
    target.mutable_at(i) = b.target_mean, rendered.mutable_at(i) = b.rendered_mean;
    count.mutable_at(i) = static_cast<std::int64_t>(b.count);
  }
  return py::dict("sigma"_a = s.sigma, "gamma"_a = s.gamma, "mae"_a = s.mae, "rmse"_a = s.rmse,
                  "psnr"_a = s.psnr, "ssim"_a = s.ssim, "fit_r2"_a = s.fit_r2,
                  "curve"_a = py::dict("lo"_a = lo, "hi"_a = hi, "count"_a = count,
                                       "target"_a = target, "rendered"_a = rendered));
}

py::dict evaluate_drawing(const py::handle& image, const py::handle& drawing,
                          const std::optional<std::vector<double>>& sigmas,
                          const std::optional<int>& points, int bins, int supersample,
                          const std::optional<std::string>& tone_space,
                          const py::object& progress) {
  Drawing d;
  EvalOptions eo;
  std::optional<ToneSpace> space;  // the drawing's: a render's, or recorded in its SVG
  if (py::isinstance<PyDrawing>(drawing)) {
    const auto& pd = drawing.cast<const PyDrawing&>();
    d = pd.drawing;
    eo.point_count = pd.points;
    space = pd.tone_space;
  } else {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(drawing));
    const SvgFile file =
        call_released(py::none(), [&](const ProgressCallback&) { return read_svg_file(path); });
    d = source_drawing(file);  // a page plot back on its image
    space = file.tone_space;
  }
  if (sigmas) eo.sigmas = *sigmas;
  if (points) eo.point_count = *points;
  eo.bins = bins;
  eo.supersample = supersample;
  eo.validate();
  if (tone_space) space = parse_tone_space(*tone_space);
  const Image img = to_image(image);
  const ToneReport t = call_released(progress, [&](const ProgressCallback& p) {
    eo.progress = p;
    return evaluate(d, darkness(img, space.value_or(kDefaultToneSpace)), eo);
  });
  py::list per_sigma;
  for (const SigmaReport& s : t.per_sigma) per_sigma.append(sigma_dict(s));
  return py::dict("ink_ratio"_a = t.ink_ratio, "target_ink"_a = t.target_ink,
                  "rendered_ink"_a = t.rendered_ink, "point_count"_a = t.point_count,
                  "spacing"_a = t.spacing, "per_sigma"_a = per_sigma);
}

py::array_t<float> sample() {
  const Image img = sample_image();
  py::array_t<float> a({static_cast<py::ssize_t>(img.height), static_cast<py::ssize_t>(img.width)});
  std::copy(img.grey.begin(), img.grey.end(), a.mutable_data());
  return a;
}

}  // namespace
}  // namespace scribble::python

PYBIND11_MODULE(_scribble, m) {
  using namespace scribble;
  using namespace scribble::python;
  m.doc() = "scribble: photographs to pen-plotter line art with the tone right.";
  m.attr("__version__") = SCRIBBLE_VERSION;
  register_errors(m);
  define_drawing(m);
  py::list names;
  for (const StyleInfo& s : styles()) names.append(std::string(s.name));
  m.attr("STYLES") = py::tuple(names);
  // The keywords each function takes, for the test that holds the type stub to them.
  py::dict keywords;
  for (const auto& [name, groups] : {std::pair{"render", kRenderKeywords},
                                     {"preprocess", kPreprocessKeywords},
                                     {"stipple", kStippleKeywords},
                                     {"connect", kConnectKeywords},
                                     {"tsp", kTspKeywords},
                                     {"Drawing.save", kSaveKeywords}}) {
    py::list list;
    for (std::string_view k : keywords_of(groups)) list.append(std::string(k));
    keywords[name] = list;
  }
  m.attr("_KEYWORDS") = keywords;

  m.def("render", &render_image, "image"_a,
        "The whole pipeline: pre-processing, stippling, connecting at equal ink, calibration, "
        "placement on a page. Keywords as the CLI's `render` flags: style='tsp', points=5000, "
        "seed=1, preprocess, contrast, exponent, method, iterations, threads, time, kicks, "
        "line_width, compensate, calibrate=2, tone_space='linear', page, landscape, margin, align, "
        "rotate, width, "
        "pen_width, dot_size, optimize, pen_circles, speed, travel_speed, pen_lift, the "
        "writer keywords of Drawing.save(), and progress. Returns a Drawing.");
  m.def("preprocess", &preprocess_image, "image"_a,
        "The paper's pre-processing: the (H, W) float64 density p = ((1 + (K-1) d) / K)^E of "
        "darkness d (in tone_space='linear' or 'pixel', as darkness()), for contrast=K "
        "(default inf: p = d^E) and exponent=E (default 2).");
  m.def("darkness", &darkness_of, "image"_a, py::kw_only(),
        "tone_space"_a = std::string(tone_space_name(kDefaultToneSpace)),
        "Darkness as an (H, W) float64 array, its sum the image's ink: d = 1 - the linear "
        "light of the sRGB grey (tone_space='linear', the default), or d = 1 - grey "
        "('pixel', the paper's).");
  m.def("stipple", &stipple_image, "image"_a,
        "Equal-ink stipples: an (n, 2) float64 array of x, y in pixels. Keywords as the CLI's "
        "`stipple`: points=10000, method='cccvt', iterations=20, seed=1, threads=0, "
        "preprocess=False, contrast, exponent, tone_space='linear', progress.");
  static const std::string connect_doc =
      "Connects (n, 2) points inside the frame [0, width] x [0, height] (default: their "
      "extent) into a Drawing. Keywords: style='delaunay', time=" +
      py::str(py::float_(ConnectOptions{}.tour.time_limit)).cast<std::string>() +
      ", kicks, seed (tsp), line_width (fixed) or ink (pixels^2, e.g. darkness(image).sum(): "
      "the line width for equal ink), compensate, progress.";
  m.def("connect", &connect_points, "points"_a, "width"_a = py::none(), "height"_a = py::none(),
        connect_doc.c_str());
  m.def("tsp", &tsp_points, "points"_a,
        "A closed tour through (n, 2) points: a permutation of 0..n-1 (int64). Keywords: "
        "time=1 (seconds), kicks=-1 (a count makes it machine-independent), seed=1, progress.");
  m.def("evaluate", &evaluate_drawing, "image"_a, "drawing"_a, py::kw_only(),
        "sigmas"_a = py::none(), "points"_a = py::none(), "bins"_a = 16, "supersample"_a = 4,
        "tone_space"_a = py::none(), "progress"_a = py::none(),
        "How faithfully `drawing` (a Drawing, or the path of an SVG scribble wrote) reproduces "
        "the tone of `image`: ink_ratio and, per blur sigma (default 1 and 2 point spacings), "
        "gamma, mae, rmse, psnr, ssim and the tone curve. The darkness is taken in the "
        "drawing's tone space (a render's, or the one its SVG records), unless tone_space= "
        "('linear' or 'pixel') is given; else linear.");
  m.def("sample_image", &sample,
        "The built-in sample photograph (camera.png) as an (H, W) float32 grey array in 0..1.");
}
