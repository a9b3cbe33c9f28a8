// Progress reporting. The library never prints: long stages call a ProgressCallback, and the
// caller decides what to show. Returning false from the callback cancels the stage, which then
// throws scribble::Cancelled.
#pragma once

#include <functional>
#include <string_view>

namespace scribble {

struct Progress {
  std::string_view stage;  // e.g. "stipple", "tour"
  double fraction = 0.0;   // 0..1, best estimate of the stage's work done
  // Set by render(), whose job runs several stages and renders: the whole job's fraction done
  // (0..1, from the work it has planned so far; < 0 when not known) and the point count of the
  // render under way (0 when none).
  double job = -1.0;
  int points = 0;
};

using ProgressCallback = std::function<bool(const Progress&)>;

// Calls `cb` (if set) and throws Cancelled if it returns false.
void report_progress(const ProgressCallback& cb, std::string_view stage, double fraction);

}  // namespace scribble
