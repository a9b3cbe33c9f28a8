#include <cmath>
#include <string>
#include <utility>

#include "scribble/error.hpp"
#include "scribble/limits.hpp"
#include "scribble/tsp.hpp"

namespace scribble {

void TourOptions::validate() const {
  if (!(time_limit >= 0.0) || !std::isfinite(time_limit) || time_limit > 1e6) {
    throw OptionError("time_limit", "must be a number of seconds in [0, 1e6]");
  }
  if (max_kicks < -1) throw OptionError("max_kicks", "must be -1 (no limit) or a count >= 0");
  for (const auto& [value, field] : {std::pair{kicks_per_point, "kicks_per_point"},
                                     std::pair{cheap_kicks_per_point, "cheap_kicks_per_point"}}) {
    if (!(value >= 0.0) || value > 1e6) throw OptionError(field, "must be a number in [0, 1e6]");
  }
  if (threads < 0 || threads > limits::kMaxThreads) {
    throw OptionError("threads", "must be 0 (one per core).." +
                                     std::to_string(limits::kMaxThreads) + ", got " +
                                     std::to_string(threads));
  }
}

}  // namespace scribble
