// The limits that hold for untrusted input, in one place (docs/security.md tables them). Each
// is checked before the work or allocation it bounds, and while reading, so a pipe or a device
// cannot get past it. Exceeding one throws Error with a message naming the limit.
#pragma once

#include <cstddef>

namespace scribble::limits {

// Bytes read from one input file, standard input, a pipe or a device.
inline constexpr std::size_t kImageFileBytes = std::size_t{1} << 30;   // 1 GiB
inline constexpr std::size_t kPointFileBytes = std::size_t{2} << 30;   // 2 GiB
inline constexpr std::size_t kTsplibFileBytes = std::size_t{2} << 30;  // 2 GiB
inline constexpr std::size_t kSvgFileBytes = std::size_t{64} << 20;    // 64 MiB
inline constexpr std::size_t kPenFileBytes = std::size_t{1} << 20;     // 1 MiB

// Points in a point file, stipples, TSPLIB nodes, rectangles.
inline constexpr std::size_t kMaxPoints = 50'000'000;
// Magnitude of a coordinate in a point file or TSPLIB file (beyond it distances lose integers).
inline constexpr double kMaxCoordinate = 1e9;

// Physical sizes (mm): a page, a --width, a pen. 100 m is beyond any plotter.
inline constexpr double kMaxPhysicalMm = 1e5;
// G-code feed rates (mm/min), and the wait after a pen move (s).
inline constexpr double kMaxFeed = 1e6;
inline constexpr double kMaxDwellSeconds = 60.0;
// PNG previews: pixels per inch (the raster itself is bounded by rasterize()).
inline constexpr double kMinDpi = 10.0;
inline constexpr double kMaxDpi = 4800.0;
// Worker threads a stage may be asked for.
inline constexpr int kMaxThreads = 256;

}  // namespace scribble::limits
