// G-code for pen plotters: the machine dialects in one table, and the settings behind them.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "scribble/geometry.hpp"
#include "scribble/plot.hpp"

namespace scribble {

// The page corner at the machine's (0, 0); X runs along the page's width and Y along its
// height, both >= 0 on the page.
enum class Corner { kBottomLeft, kTopLeft, kBottomRight, kTopRight };

struct GcodeOptions {
  std::string pen_up = "G0 Z2";
  std::string pen_down = "G1 Z0 F600";
  double dwell_s = 0.0;         // > 0: G4 after every pen move, so the pen settles
  bool dwell_in_ms = false;     // G4 P in milliseconds (Marlin) rather than seconds (GRBL)
  bool feed_on_travel = false;  // G0 carries F (Marlin honours it; GRBL ignores it)
  // An M400 line before each pen command: Marlin runs M280 (servo) at once, before the moves
  // still queued, and reads one command per line, so the wait cannot share the pen's line.
  bool wait_before_pen = false;
  double feed = 1500.0;         // drawing, mm/min
  double travel_feed = 3000.0;  // pen up, mm/min (GRBL: its own rapid rate; the estimate's)
  Corner origin = Corner::kBottomLeft;
  bool mirror_x = false;  // the drawing flipped left-right on the page (a reversed X axis)
  bool mirror_y = false;  // flipped top-bottom
  // Machine X, Y (mm) where the pen waits at a pen change (M0) and at the end; unset: (0, 0).
  std::optional<Point> park;

  // Throws OptionError("gcode.<member>") unless feeds are in [1, limits::kMaxFeed] mm/min, the
  // dwell 0 or in [0.001, limits::kMaxDwellSeconds], the park position within
  // limits::kMaxPhysicalMm, and each pen command one non-empty line of at most 64 printable
  // ASCII characters with its ( ) comments closed.
  void validate() const;
};

struct GcodeDialect {
  std::string_view name;
  std::string_view description;
  GcodeOptions options;
};
// grbl-z (the default), grbl-servo, marlin, marlin-servo.
std::span<const GcodeDialect> gcode_dialects();
// The named dialect's options (case-insensitive); throws OptionError("gcode.dialect", ...).
GcodeOptions gcode_dialect(std::string_view name);

// The settings as users write them (the CLI's --gcode-origin, --gcode-mirror, --gcode-park):
// "bottom-left", "top-left", "bottom-right" or "top-right", else OptionError("gcode.origin");
Corner parse_corner(std::string_view text);
// "x", "y", "xy" or "none" into mirror_x and mirror_y, else OptionError("gcode.mirror");
void parse_mirror(std::string_view text, GcodeOptions& gcode);
// "X,Y" machine coordinates in mm (each a length with an optional unit and sign), else
// OptionError("gcode.park").
Point parse_park(std::string_view text);

// The plot-time estimate's speeds for this G-code: its feeds, and a pen lift that waits for
// both dwells on top of `lift`'s own time.
PlotSpeeds gcode_speeds(const GcodeOptions& gcode, const PlotSpeeds& lift);

}  // namespace scribble
