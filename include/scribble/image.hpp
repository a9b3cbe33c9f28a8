// Grey images and the density map every stage works on.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace scribble {

// Default cap on the pixel count of a decoded image (width * height). Decoders check the
// declared size against it before allocating anything.
constexpr std::size_t kDefaultMaxPixels = std::size_t{1} << 27;  // 134 M pixels

// A grey image, row-major, values in [0, 1] with 0 = black and 1 = white.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> grey;  // width * height
  // Empty, or 3 per pixel (R, G, B): the decoded sRGB colour composited on white, before the
  // luma that `grey` holds (kept with LoadOptions::keep_colour for colour separation).
  std::vector<float> rgb;

  float at(int x, int y) const { return grey[static_cast<std::size_t>(y) * width + x]; }
};

// The sRGB transfer function (IEC 61966-2-1) and its inverse, on [0, 1]: encoded pixel values
// to linear light (reflectance) and back.
double srgb_to_linear(double encoded);
double linear_to_srgb(double linear);

struct LoadOptions {
  std::size_t max_pixels = kDefaultMaxPixels;  // refuse larger images with a clear error
  bool keep_colour = false;                    // also fill Image::rgb (3 floats more per pixel)
};

// Decodes PNG (1-16 bit, grey/RGB/palette, alpha composited on white), JPEG, or PNM
// (P1-P6, 8/16 bit), choosing by content, not by name. Colour becomes luma with Rec. 601
// weights (0.299 R + 0.587 G + 0.114 B) on the stored (gamma-encoded) values.
// Throws Error("<path>", reason) on any failure.
Image load_image(const std::string& path, const LoadOptions& options = {});
Image decode_image(const std::vector<std::uint8_t>& bytes, const std::string& name,
                   const LoadOptions& options = {});

// An image from samples in memory (numpy arrays, generated images): row-major, `channels` per
// pixel (1 grey, 2 grey + alpha, 3 RGB, 4 RGBA), each in [0, 1] (clamped), converted as
// load_image converts decoded pixels (alpha composited on white, Rec. 601 luma). Throws
// Error(name, ...) when samples.size() != width * height * channels, for 0 or more than 4
// channels, a non-finite sample, or a size load_image would refuse.
Image image_from_samples(std::span<const float> samples, int width, int height, int channels,
                         const std::string& name = "image", const LoadOptions& options = {});

// The built-in sample photograph (camera.png, CC0, see data/LICENSES.md).
Image sample_image(const LoadOptions& options = {});

// Writes an 8-bit RGB PNG (3 values per pixel), atomically; `path` "-" writes to stdout.
void write_rgb_png(const std::vector<std::uint8_t>& rgb8, int width, int height,
                   const std::string& path);

// Writes an 8-bit grey PNG (values rounded from `grey`), atomically (temp file + rename).
// `path` "-" writes to stdout.
void write_grey_png(const std::vector<std::uint8_t>& grey8, int width, int height,
                    const std::string& path);

}  // namespace scribble
