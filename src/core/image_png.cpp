// PNG decoding and encoding with libpng's simplified API (png_image), which handles every
// bit depth, colour type, palette, tRNS and interlacing. We ask for 8-bit sRGB RGBA and do
// the compositing on white and the luma conversion ourselves, so the formula is ours.
#include <png.h>

#include <cstring>

#include "core/image_decode.hpp"
#include "core/output_file.hpp"
#include "scribble/error.hpp"
#include "scribble/image.hpp"

namespace scribble {
namespace detail {

Image decode_png(const std::uint8_t* data, std::size_t size, const std::string& name,
                 const LoadOptions& options) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, data, size)) {
    throw Error(name, std::string("not a readable PNG: ") + img.message);
  }
  // png_image_finish_read frees libpng's state, and so must every early exit.
  struct Guard {
    png_image* image;
    ~Guard() { png_image_free(image); }
  } guard{&img};
  check_image_size(img.width, img.height, name, options);
  img.format = PNG_FORMAT_RGBA;
  // Without gAMA/sRGB chunks libpng takes 16-bit samples as linear light; like 8-bit ones they
  // are almost always gamma-encoded, so keep their stored values.
  img.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;
  std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, rgba.data(), 0, nullptr)) {
    throw Error(name, std::string("corrupt PNG: ") + img.message);
  }
  return rgba_to_image(rgba.data(), static_cast<int>(img.width), static_cast<int>(img.height),
                       options);
}

}  // namespace detail

namespace {

void write_png(const std::vector<std::uint8_t>& samples, int width, int height, int channels,
               const std::string& path) {
  if (width <= 0 || height <= 0 ||
      samples.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                            static_cast<std::size_t>(channels)) {
    throw Error(path, "image size does not match its pixels");
  }
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(width);
  img.height = static_cast<png_uint_32>(height);
  img.format = channels == 3 ? PNG_FORMAT_RGB : PNG_FORMAT_GRAY;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&img, nullptr, &size, 0, samples.data(), 0, nullptr)) {
    throw Error(path, std::string("cannot encode PNG: ") + img.message);
  }
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&img, bytes.data(), &size, 0, samples.data(), 0, nullptr)) {
    throw Error(path, std::string("cannot encode PNG: ") + img.message);
  }
  bytes.resize(size);
  detail::write_output(path, bytes);
}

}  // namespace

void write_grey_png(const std::vector<std::uint8_t>& grey8, int width, int height,
                    const std::string& path) {
  write_png(grey8, width, height, 1, path);
}

void write_rgb_png(const std::vector<std::uint8_t>& rgb8, int width, int height,
                   const std::string& path) {
  write_png(rgb8, width, height, 3, path);
}

}  // namespace scribble
