#include "pipeline/job_progress.hpp"

#include <algorithm>

namespace scribble::detail {

void JobProgress::begin(double cost, int points, double first_share) {
  done_ += cost_;
  cost_ = cost;
  points_ = points;
  first_share_ = std::clamp(first_share, 0.0, 1.0);
  planned_ = std::max(planned_, done_ + cost_);  // more work than planned (pen steps)
}

ProgressCallback JobProgress::stages(std::string tail) {
  if (!callback_) return {};
  return [this, tail = std::move(tail)](const Progress& p) { return report(p, tail); };
}

bool JobProgress::report(const Progress& p, const std::string& tail) {
  const bool first = p.stage == "stipple";
  const double f = std::clamp(p.fraction, 0.0, 1.0);
  const double within = first ? first_share_ * f : first_share_ + (1.0 - first_share_) * f;
  const std::string stage = std::string(p.stage) + tail;
  Progress out = p;
  out.stage = stage;
  if (planned_ > 0.0) {
    // When the plan grows (a pen step it did not count), the figure waits rather than step back.
    shown_ = std::max(shown_, std::min(1.0, (done_ + within * cost_) / planned_));
    out.job = shown_;
  } else {
    out.job = -1.0;
  }
  out.points = points_;
  return callback_(out);
}

}  // namespace scribble::detail
