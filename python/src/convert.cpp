// numpy arrays to the library's value types and back, progress and cancellation across the
// GIL, and the library's errors as Python exceptions.
#include <cmath>

#include "binding.hpp"

namespace scribble::python {

Image to_image(const py::handle& image) {
  const py::module_ os = py::module_::import("os");
  if (py::isinstance<py::str>(image) || py::isinstance(image, os.attr("PathLike"))) {
    const std::string path = py::str(os.attr("fspath")(image));
    return call_released(py::none(), [&](const ProgressCallback&) { return load_image(path); });
  }
  if (!py::isinstance<py::array>(image)) {
    throw py::type_error("image: expected a path or a numpy array, got " +
                         std::string(py::str(py::type::of(image).attr("__name__"))));
  }
  const auto array = py::reinterpret_borrow<py::array>(image);
  const char kind = array.dtype().kind();
  const bool bytes = array.dtype().is(py::dtype::of<std::uint8_t>());
  if (!bytes && kind != 'f') {
    throw py::value_error("image: expected a uint8 array (0..255) or a float array (0..1), got " +
                          std::string(py::str(array.dtype())));
  }
  if (array.ndim() != 2 && array.ndim() != 3) {
    throw py::value_error("image: expected a 2-D (H, W) or 3-D (H, W, channels) array, got " +
                          std::to_string(array.ndim()) + "-D");
  }
  const auto height = static_cast<int>(array.shape(0));
  const auto width = static_cast<int>(array.shape(1));
  const int channels = array.ndim() == 3 ? static_cast<int>(array.shape(2)) : 1;
  std::vector<float> samples;
  if (bytes) {
    const auto b = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>(array);
    samples.resize(static_cast<std::size_t>(b.size()));
    for (std::size_t i = 0; i < samples.size(); ++i) samples[i] = b.data()[i] / 255.0f;
  } else {
    const auto f = py::array_t<float, py::array::c_style | py::array::forcecast>(array);
    samples.assign(f.data(), f.data() + f.size());
  }
  return image_from_samples(samples, width, height, channels);
}

std::vector<Point> to_points(const py::handle& points) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
  if (!a || a.ndim() != 2 || a.shape(1) != 2) {
    throw py::value_error("points: expected an (n, 2) array of coordinates");
  }
  std::vector<Point> out(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = {a.data()[2 * i], a.data()[2 * i + 1]};
    if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y)) {
      throw py::value_error("points: point " + std::to_string(i) + " is not finite");
    }
  }
  return out;
}

py::array_t<double> from_points(const std::vector<Point>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  double* d = a.mutable_data();
  for (std::size_t i = 0; i < points.size(); ++i) {
    d[2 * i] = points[i].x;
    d[2 * i + 1] = points[i].y;
  }
  return a;
}

py::array_t<double> from_raster(const std::vector<double>& values, int width, int height) {
  py::array_t<double> a({static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width)});
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

bool CallState::report(const Progress& p) {
  py::gil_scoped_acquire gil;
  if (error_) return false;
  try {
    if (!progress_.is_none()) {
      py::dict d;
      d["stage"] = py::str(std::string(p.stage));
      d["fraction"] = p.fraction;
      d["job"] = p.job;
      d["points"] = p.points;
      if (progress_(d).is(py::bool_(false))) {
        return false;
      }
    }
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  } catch (py::error_already_set& e) {
    error_ = std::move(e);
    return false;
  }
  return true;
}

void CallState::raise() {
  if (error_) throw *error_;
  throw Cancelled();
}

void register_errors(py::module_& m) {
  static py::exception<Error> error(m, "Error");
  static py::exception<Cancelled> cancelled(m, "Cancelled", error.ptr());
  error.doc() = "A failure of the library: bad input, a resource limit, a failed write.";
  cancelled.doc() = "A progress callback returned False.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Cancelled& e) {
      PyErr_SetString(cancelled.ptr(), e.what());
    } catch (const OptionError& e) {
      const std::string message = std::string(keyword_for_field(e.field())) + ": " + e.reason();
      PyErr_SetString(PyExc_ValueError, message.c_str());
    } catch (const Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });
}

}  // namespace scribble::python
