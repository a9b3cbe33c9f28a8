// load_image(): reads the file, picks the decoder by magic bytes, guards the size.
#include <algorithm>
#include <cmath>

#include "core/image_decode.hpp"
#include "core/output_file.hpp"
#include "scribble/error.hpp"
#include "scribble/image.hpp"
#include "scribble/limits.hpp"

namespace scribble {
namespace detail {

extern const unsigned char kSampleCameraPng[];
extern const std::size_t kSampleCameraPng_size;

void check_image_size(std::uint64_t width, std::uint64_t height, const std::string& name,
                      const LoadOptions& options) {
  if (width == 0 || height == 0) throw Error(name, "image has zero width or height");
  if (width > (1u << 30) || height > (1u << 30) || width * height > options.max_pixels) {
    throw Error(name, "image is " + std::to_string(width) + "x" + std::to_string(height) +
                          ", more than the limit of " + std::to_string(options.max_pixels) +
                          " pixels (raise it with --max-pixels)");
  }
}

Image rgba_to_image(const std::uint8_t* rgba, int width, int height, const LoadOptions& options) {
  Image img;
  img.width = width;
  img.height = height;
  img.grey.resize(static_cast<std::size_t>(width) * height);
  if (options.keep_colour) img.rgb.resize(3 * img.grey.size());
  for (std::size_t i = 0; i < img.grey.size(); ++i) {
    const std::uint8_t* p = rgba + 4 * i;
    const double luma = rec601_luma(p[0], p[1], p[2]);
    const double a = p[3] / 255.0;
    auto on_white = [a](double v) {
      return static_cast<float>((a * v + (1.0 - a) * 255.0) / 255.0);
    };
    img.grey[i] = on_white(luma);
    if (options.keep_colour) {
      for (int c = 0; c < 3; ++c) img.rgb[3 * i + c] = on_white(p[c]);
    }
  }
  return img;
}

}  // namespace detail

namespace {

enum class Kind { kPng, kJpeg, kPnm };

// By the signature in the first bytes; throws unless it is one we decode.
Kind kind_of(const std::uint8_t* d, std::size_t n, const std::string& name) {
  if (n == 0) throw Error(name, "empty file");
  static const std::uint8_t kPng[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n >= 8 && std::equal(kPng, kPng + 8, d)) return Kind::kPng;
  if (n >= 3 && d[0] == 0xff && d[1] == 0xd8 && d[2] == 0xff) return Kind::kJpeg;
  if (n >= 2 && d[0] == 'P' && d[1] >= '1' && d[1] <= '6') return Kind::kPnm;
  throw Error(name, "not a PNG, JPEG or PNM image");
}

Image decode_bytes(const std::uint8_t* d, std::size_t n, const std::string& name,
                   const LoadOptions& options) {
  switch (kind_of(d, n, name)) {
    case Kind::kPng:
      return detail::decode_png(d, n, name, options);
    case Kind::kJpeg:
      return detail::decode_jpeg(d, n, name, options);
    case Kind::kPnm:
      break;
  }
  return detail::decode_pnm(d, n, name, options);
}

}  // namespace

Image decode_image(const std::vector<std::uint8_t>& bytes, const std::string& name,
                   const LoadOptions& options) {
  return decode_bytes(bytes.data(), bytes.size(), name, options);
}

Image load_image(const std::string& path, const LoadOptions& options) {
  // A compressed image can be far smaller than its pixels; the decoders enforce max_pixels.
  const std::string name = path == "-" ? std::string("stdin") : path;
  auto bytes = [](std::string_view s) { return reinterpret_cast<const std::uint8_t*>(s.data()); };
  const std::string data = detail::read_input(
      path, limits::kImageFileBytes, detail::Content::kBinary,
      [&](std::string_view start) { kind_of(bytes(start), start.size(), name); });
  return decode_bytes(bytes(data), data.size(), name, options);
}

Image image_from_samples(std::span<const float> samples, int width, int height, int channels,
                         const std::string& name, const LoadOptions& options) {
  if (channels < 1 || channels > 4) {
    throw Error(name, "expected 1 to 4 channels (grey, grey + alpha, RGB, RGBA), got " +
                          std::to_string(channels));
  }
  detail::check_image_size(width > 0 ? static_cast<std::uint64_t>(width) : 0,
                           height > 0 ? static_cast<std::uint64_t>(height) : 0, name, options);
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const auto c = static_cast<std::size_t>(channels);
  if (samples.size() != pixels * c) {
    throw Error(name, "expected " + std::to_string(pixels * c) + " samples for " +
                          std::to_string(width) + "x" + std::to_string(height) + "x" +
                          std::to_string(channels) + ", got " + std::to_string(samples.size()));
  }
  Image img;
  img.width = width;
  img.height = height;
  img.grey.resize(pixels);
  const bool colour = channels >= 3;
  if (colour && options.keep_colour) img.rgb.resize(3 * pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* p = samples.data() + c * i;
    for (std::size_t k = 0; k < c; ++k) {
      if (!std::isfinite(p[k])) throw Error(name, "a sample is not a finite number");
    }
    auto at = [&](std::size_t k) { return std::clamp(static_cast<double>(p[k]), 0.0, 1.0); };
    const double luma = colour ? detail::rec601_luma(at(0), at(1), at(2)) : at(0);
    const bool alpha = channels == 2 || channels == 4;
    const double a = alpha ? at(c - 1) : 1.0;
    img.grey[i] = static_cast<float>(a * luma + (1.0 - a));  // on white
    if (!img.rgb.empty()) {
      for (std::size_t k = 0; k < 3; ++k)
        img.rgb[3 * i + k] = static_cast<float>(a * at(k) + (1.0 - a));
    }
  }
  return img;
}

Image sample_image(const LoadOptions& options) {
  std::vector<std::uint8_t> bytes(detail::kSampleCameraPng,
                                  detail::kSampleCameraPng + detail::kSampleCameraPng_size);
  return decode_image(bytes, "sample image", options);
}

}  // namespace scribble
