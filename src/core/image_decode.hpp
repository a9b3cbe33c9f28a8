// Per-format decoders behind load_image(); each throws Error(name, reason).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "scribble/image.hpp"

namespace scribble::detail {

// Throws unless 1 <= width, height and width * height <= options.max_pixels.
void check_image_size(std::uint64_t width, std::uint64_t height, const std::string& name,
                      const LoadOptions& options);

// Rec. 601 luma of gamma-encoded R, G, B: every decoder's colour to grey.
inline double rec601_luma(double r, double g, double b) {
  return 0.299 * r + 0.587 * g + 0.114 * b;
}

// Composites 8-bit RGBA on white and converts to Rec. 601 luma in [0, 1] (and keeps the colour
// with options.keep_colour).
Image rgba_to_image(const std::uint8_t* rgba, int width, int height, const LoadOptions& options);

Image decode_png(const std::uint8_t* data, std::size_t size, const std::string& name,
                 const LoadOptions& options);
Image decode_jpeg(const std::uint8_t* data, std::size_t size, const std::string& name,
                  const LoadOptions& options);
Image decode_pnm(const std::uint8_t* data, std::size_t size, const std::string& name,
                 const LoadOptions& options);

}  // namespace scribble::detail
