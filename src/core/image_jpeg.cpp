// JPEG decoding with libjpeg(-turbo). libjpeg reports fatal errors through error_exit, which
// must not return: we longjmp back and turn it into an Error. The functions that call setjmp
// (read_header, read_pixels) hold no objects with destructors, so the longjmp skips none;
// buffers are allocated outside them.
#include <csetjmp>
#include <cstddef>
#include <cstdio>
#include <vector>

// jpeglib.h needs size_t and FILE declared before it.
#include <jpeglib.h>
// jerror.h after jpeglib.h: the warning codes.
#include <jerror.h>

#include "core/image_decode.hpp"
#include "scribble/error.hpp"

namespace scribble::detail {
namespace {

struct Decoder {
  jpeg_decompress_struct cinfo;
  jpeg_error_mgr err;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void on_error(j_common_ptr cinfo) {
  auto* d = static_cast<Decoder*>(cinfo->client_data);
  (*cinfo->err->format_message)(cinfo, d->message);
  std::longjmp(d->jump, 1);
}

// Warnings are not printed (the library never prints), but those that mean the data ran out
// are errors: libjpeg would fill the missing rows with grey and carry on.
void on_message(j_common_ptr cinfo, int level) {
  const int code = cinfo->err->msg_code;
  if (level == -1 && (code == JWRN_JPEG_EOF || code == JWRN_HIT_MARKER)) on_error(cinfo);
}

bool read_header(Decoder& d, const std::uint8_t* data, std::size_t size) {
  d.cinfo.err = jpeg_std_error(&d.err);
  d.err.error_exit = on_error;
  d.err.emit_message = on_message;
  if (setjmp(d.jump)) return false;
  jpeg_create_decompress(&d.cinfo);
  d.cinfo.client_data = &d;
  jpeg_mem_src(&d.cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(&d.cinfo, TRUE);
  const bool cmyk = d.cinfo.jpeg_color_space == JCS_CMYK || d.cinfo.jpeg_color_space == JCS_YCCK;
  d.cinfo.out_color_space = cmyk ? JCS_CMYK : JCS_RGB;
  return true;
}

// Decodes into `rgba` (w * h * 4) using `line` (w * 4) as scanline buffer.
bool read_pixels(Decoder& d, std::uint8_t* rgba, JSAMPLE* line) {
  if (setjmp(d.jump)) return false;
  jpeg_start_decompress(&d.cinfo);
  const auto w = d.cinfo.output_width;
  const int comps = d.cinfo.output_components;
  const bool cmyk = d.cinfo.out_color_space == JCS_CMYK;
  while (d.cinfo.output_scanline < d.cinfo.output_height) {
    const auto y = d.cinfo.output_scanline;
    jpeg_read_scanlines(&d.cinfo, &line, 1);
    std::uint8_t* out = rgba + static_cast<std::size_t>(y) * w * 4;
    for (std::size_t x = 0; x < w; ++x) {
      const JSAMPLE* s = line + x * comps;
      for (int c = 0; c < 3; ++c) {
        // Adobe CMYK JPEGs store inverted values (255 - ink), so RGB = C' K' / 255.
        out[4 * x + c] = cmyk ? static_cast<std::uint8_t>(s[c] * s[3] / 255) : s[c];
      }
      out[4 * x + 3] = 255;
    }
  }
  jpeg_finish_decompress(&d.cinfo);
  return true;
}

}  // namespace

Image decode_jpeg(const std::uint8_t* data, std::size_t size, const std::string& name,
                  const LoadOptions& options) {
  Decoder d{};
  if (!read_header(d, data, size)) {
    jpeg_destroy_decompress(&d.cinfo);
    throw Error(name, std::string("not a readable JPEG: ") + d.message);
  }
  const auto w = d.cinfo.image_width, h = d.cinfo.image_height;
  try {
    check_image_size(w, h, name, options);
  } catch (...) {
    jpeg_destroy_decompress(&d.cinfo);
    throw;
  }
  // Output size equals image size at scale 1/1; 4 bytes per pixel covers RGB and CMYK.
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
  std::vector<JSAMPLE> line(static_cast<std::size_t>(w) * 4);
  const bool ok = read_pixels(d, rgba.data(), line.data());
  jpeg_destroy_decompress(&d.cinfo);
  if (!ok) throw Error(name, std::string("corrupt JPEG: ") + d.message);
  return rgba_to_image(rgba.data(), static_cast<int>(w), static_cast<int>(h), options);
}

}  // namespace scribble::detail
