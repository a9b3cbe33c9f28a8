#include "scribble/progress.hpp"

#include "scribble/error.hpp"

namespace scribble {

void report_progress(const ProgressCallback& cb, std::string_view stage, double fraction) {
  if (!cb) return;
  Progress p;
  p.stage = stage;
  p.fraction = fraction;
  if (!cb(p)) throw Cancelled();
}

}  // namespace scribble
