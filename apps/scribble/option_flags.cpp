// Library option fields (OptionError::field) and the flags that set them.
#include "option_flags.hpp"

#include <array>

namespace scribble::cli {

std::span<const OptionFlag> option_flags() {
  static constexpr std::array<OptionFlag, 45> kFlags{{
      {"style", "--style", "render"},
      {"pens", "--pens", "render"},
      {"tone_space", "--tone-space", "render"},
      {"method", "--method", "stipple"},
      {"count", "--points", "stipple"},
      {"max_iterations", "--iterations", "stipple"},
      {"threads", "--threads", "stipple"},
      {"contrast", "--contrast", "preprocess"},
      {"exponent", "--exponent", "preprocess"},
      {"time_limit", "--time", "tsp"},
      {"max_kicks", "--kicks", "tsp"},
      {"fixed_width", "--line-width", "render"},
      {"passes", "--calibrate", "render"},
      {"dot_diameter", "--dot-diameter", "stipple"},
      {"page", "--page", "render"},
      {"margin_mm", "--margin", "render"},
      {"width_mm", "--width", "render"},
      {"pen_width_mm", "--pen-width", "render"},
      {"draw_mm_per_s", "--speed", "render"},
      {"travel_mm_per_s", "--travel-speed", "render"},
      {"seconds_per_lift", "--pen-lift", "render"},
      {"layer_split_length", "--layer-split-length", "render"},
      {"align", "--align", "render"},
      {"dot_size_mm", "--dot-size", "render"},
      {"rotate", "--rotate", "render"},
      {"svg_unit", "--svg-unit", "render"},
      {"dpi", "--dpi", "render"},
      {"gcode.dialect", "--gcode-dialect", "render"},
      {"gcode.feed", "--gcode-feed", "render"},
      {"gcode.travel_feed", "--gcode-travel-feed", "render"},
      {"gcode.pen_up", "--gcode-pen-up", "render"},
      {"gcode.pen_down", "--gcode-pen-down", "render"},
      {"gcode.dwell_s", "--gcode-dwell", "render"},
      {"gcode.origin", "--gcode-origin", "render"},
      {"gcode.mirror", "--gcode-mirror", "render"},
      {"gcode.park", "--gcode-park", "render"},
      {"bbox", "--bbox", "connect"},
      {"sigmas", "--sigma", "evaluate"},
      {"point_count", "--points", "evaluate"},
      {"bins", "--bins", "evaluate"},
      {"supersample", "--supersample", "evaluate"},
      {"patches", "--patches", "evaluate"},
      {"kind", "--kind", "chart"},
      {"width", "--width", "chart"},
      {"height", "--height", "chart"},
  }};
  return kFlags;
}

std::string_view flag_for_field(std::string_view field) {
  for (const OptionFlag& f : option_flags()) {
    if (f.field == field) return f.flag;
  }
  return field;
}

}  // namespace scribble::cli
