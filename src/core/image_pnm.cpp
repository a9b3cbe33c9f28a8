// PNM decoding (Netpbm P1-P6): ASCII and binary bitmaps, greymaps and pixmaps, maxval up to
// 65535, '#' comments in the header. Every read is bounds-checked against the buffer.
#include <cstring>
#include <vector>

#include "core/image_decode.hpp"
#include "scribble/error.hpp"

namespace scribble::detail {
namespace {

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size, const std::string& name)
      : p_(data), end_(data + size), name_(name) {}

  // Skips whitespace and comments, then reads an unsigned decimal number.
  std::uint64_t number(const char* what) {
    skip_space();
    if (p_ == end_ || *p_ < '0' || *p_ > '9') fail(std::string("missing or truncated ") + what);
    std::uint64_t v = 0;
    while (p_ != end_ && *p_ >= '0' && *p_ <= '9') {
      v = v * 10 + static_cast<std::uint64_t>(*p_++ - '0');
      if (v > (std::uint64_t{1} << 40)) fail(std::string(what) + " is too large");
    }
    return v;
  }
  // An ASCII bit for P1: '0' or '1', possibly without separating whitespace.
  int bit() {
    skip_space();
    if (p_ == end_ || (*p_ != '0' && *p_ != '1')) fail("truncated or invalid bitmap data");
    return *p_++ - '0';
  }
  // After the header: exactly one whitespace byte precedes binary data. A comment there ends
  // with its newline, which is that byte (as libnetpbm's pm_getc reads it).
  void single_space() {
    if (p_ != end_ && *p_ == '#') {
      while (p_ != end_ && *p_ != '\n' && *p_ != '\r') ++p_;
    }
    if (p_ == end_ || !std::strchr(" \t\r\n", *p_) || *p_ == '\0') fail("malformed header");
    ++p_;
  }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
  const std::uint8_t* take(std::size_t n) {
    if (static_cast<std::size_t>(end_ - p_) < n) fail("truncated pixel data");
    const std::uint8_t* at = p_;
    p_ += n;
    return at;
  }
  [[noreturn]] void fail(const std::string& why) const { throw Error(name_, "bad PNM: " + why); }

 private:
  void skip_space() {
    while (p_ != end_) {
      if (*p_ == '#') {
        while (p_ != end_ && *p_ != '\n') ++p_;
      } else if (std::strchr(" \t\r\n\v\f", *p_) && *p_ != '\0') {
        ++p_;
      } else {
        break;
      }
    }
  }
  const std::uint8_t* p_;
  const std::uint8_t* end_;
  const std::string& name_;
};

}  // namespace

Image decode_pnm(const std::uint8_t* data, std::size_t size, const std::string& name,
                 const LoadOptions& options) {
  if (size < 2 || data[0] != 'P' || data[1] < '1' || data[1] > '6') {
    throw Error(name, "not a PNM image");
  }
  const int kind = data[1] - '0';
  Reader in(data + 2, size - 2, name);
  const std::uint64_t w = in.number("width");
  const std::uint64_t h = in.number("height");
  const bool bitmap = (kind == 1 || kind == 4);
  const std::uint64_t maxval = bitmap ? 1 : in.number("maxval");
  if (maxval == 0 || maxval > 65535) in.fail("maxval must be 1..65535");
  check_image_size(w, h, name, options);
  const int channels = (kind == 3 || kind == 6) ? 3 : 1;
  const bool binary = kind >= 4;
  if (binary) in.single_space();
  // Refuse before allocating when the file cannot hold the declared pixels (binary: exact
  // size; ASCII: at least one character per sample).
  const std::size_t bytes_per_sample = maxval > 255 ? 2 : 1;
  const std::uint64_t needed = kind == 4 ? (w + 7) / 8 * h
                               : binary  ? w * h * channels * bytes_per_sample
                                         : w * h * channels;
  if (needed > in.remaining()) in.fail("truncated pixel data");

  Image img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.grey.resize(w * h);
  if (channels == 3 && options.keep_colour) img.rgb.resize(3 * w * h);
  const double scale = 1.0 / static_cast<double>(maxval);
  std::vector<double> rgb(3);
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* packed = (kind == 4) ? in.take((w + 7) / 8) : nullptr;
    for (std::size_t x = 0; x < w; ++x) {
      float value;
      if (kind == 1) {
        value = in.bit() ? 0.0f : 1.0f;  // in bitmaps 1 is black
      } else if (kind == 4) {
        value = ((packed[x / 8] >> (7 - x % 8)) & 1) ? 0.0f : 1.0f;
      } else {
        for (int c = 0; c < channels; ++c) {
          std::uint64_t s;
          if (!binary) {
            s = in.number("sample");
          } else if (bytes_per_sample == 1) {
            s = *in.take(1);
          } else {
            const std::uint8_t* b = in.take(2);
            s = (std::uint64_t{b[0]} << 8) | b[1];
          }
          if (s > maxval) in.fail("sample exceeds maxval");
          rgb[c] = static_cast<double>(s) * scale;
        }
        value = channels == 1 ? static_cast<float>(rgb[0])
                              : static_cast<float>(rec601_luma(rgb[0], rgb[1], rgb[2]));
        if (!img.rgb.empty()) {
          for (int c = 0; c < 3; ++c) img.rgb[3 * (y * w + x) + c] = static_cast<float>(rgb[c]);
        }
      }
      img.grey[y * w + x] = value;
    }
  }
  return img;
}

}  // namespace scribble::detail
