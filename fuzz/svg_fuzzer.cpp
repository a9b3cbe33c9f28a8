// Fuzzes the SVG reader behind `evaluate` and `stats`.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scribble/error.hpp"
#include "scribble/svg_read.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const scribble::Drawing d = scribble::parse_svg_drawing(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
    (void)d;
  } catch (const scribble::Error&) {
  }
  return 0;
}
