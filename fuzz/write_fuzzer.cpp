// Fuzzes the vector writers (SVG, EPS, HPGL, G-code) with arbitrary doubles — huge, tiny,
// negative, non-finite — in the drawing and the options: each call either throws Error or
// writes printable ASCII lines holding ordinary numbers.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "output/encode.hpp"
#include "scribble/error.hpp"

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}
  bool empty() const { return p_ == end_; }
  std::uint8_t byte() { return p_ == end_ ? 0 : *p_++; }
  // Half the time a raw bit pattern (any double at all), else a small number.
  double number() {
    if (byte() & 1) {
      double v = 0.0;
      std::uint8_t raw[sizeof v] = {};
      for (auto& b : raw) b = byte();
      std::memcpy(&v, raw, sizeof v);
      return v;
    }
    return (static_cast<double>(byte()) - 64.0) * (1 + byte() % 8);
  }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using scribble::Format;
  Bytes in(data, size);
  const Format formats[] = {Format::kSvg, Format::kEps, Format::kHpgl, Format::kGcode};
  const Format format = formats[in.byte() % 4];
  scribble::WriteOptions o;
  const std::uint8_t which = in.byte();
  if (which & 1) o.width_mm = in.number();
  if (which & 2) o.gcode.feed = in.number();
  if (which & 4) o.gcode.travel_feed = in.number();
  if (which & 8) o.layer_split_length = in.number();
  if (which & 16) {
    for (double& b : o.bbox) b = in.number();
  }
  scribble::Drawing d;
  d.width = in.number();
  d.height = in.number();
  d.line_width = in.number();
  d.dot_diameter = in.number();
  while (!in.empty() && d.lines.size() < 64) {
    scribble::Polyline line;
    line.closed = in.byte() & 1;
    for (int k = 1 + in.byte() % 6; k > 0 && !in.empty(); --k) {
      line.points.push_back({in.number(), in.number()});
    }
    if (in.byte() & 1) d.dots.push_back({in.number(), in.number()});
    d.lines.push_back(std::move(line));
  }
  std::string out;
  try {
    out = scribble::detail::encode_vector(d, format, o, "fuzz");
  } catch (const scribble::Error&) {
    return 0;
  }
  for (char c : out) {
    if (c != '\n' && (c < 0x20 || c >= 0x7f)) __builtin_trap();
  }
  if (out.find("inf") != std::string::npos || out.find("nan") != std::string::npos) {
    __builtin_trap();
  }
  return 0;
}
