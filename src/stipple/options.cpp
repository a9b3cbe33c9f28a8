// Stipple options: method names, validation, and the dot-count rule of equal ink
// (n dots of diameter d carry n pi d^2 / 4 = the image's ink; Ahmed 2015).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "scribble/error.hpp"
#include "scribble/limits.hpp"
#include "scribble/names.hpp"
#include "scribble/stipple.hpp"

namespace scribble {

namespace {

// The method names, in the order of enum StippleMethod.
constexpr std::array<std::string_view, 3> kMethodNames{"cccvt", "wcvt", "sample"};
static_assert(static_cast<std::size_t>(StippleMethod::kSample) + 1 == kMethodNames.size(),
              "a method is missing from kMethodNames");

}  // namespace

StippleMethod parse_stipple_method(std::string_view name) {
  for (std::size_t i = 0; i < kMethodNames.size(); ++i) {
    if (same_name(kMethodNames[i], name)) return static_cast<StippleMethod>(i);
  }
  std::string why = "unknown method '" + std::string(name) + "'";
  if (const std::string hint = did_you_mean(name, kMethodNames); !hint.empty()) why += ", " + hint;
  why += " (";
  for (std::size_t i = 0; i < kMethodNames.size(); ++i) {
    why += (i == 0 ? "" : ", ") + std::string(kMethodNames[i]);
  }
  throw OptionError("method", why + ")");
}

std::string_view stipple_method_name(StippleMethod method) {
  const auto i = static_cast<std::size_t>(method);
  return i < kMethodNames.size() ? kMethodNames[i] : "?";
}

void StippleOptions::validate() const {
  if (count < 1 || static_cast<std::size_t>(count) > limits::kMaxPoints) {
    throw OptionError("count", "point count must be 1.." + std::to_string(limits::kMaxPoints) +
                                   ", got " + std::to_string(count));
  }
  if (max_iterations < 0 || max_iterations > 100000) {
    throw OptionError("max_iterations", "must be 0..100000, got " + std::to_string(max_iterations));
  }
  if (!(tolerance >= 0.0) || !(capacity_tolerance >= 0.0)) {
    throw OptionError("tolerance", "must be a non-negative number");
  }
  if (balance_passes < 0 || balance_passes > 100) {
    throw OptionError("balance_passes", "must be 0..100, got " + std::to_string(balance_passes));
  }
  if (threads < 0 || threads > limits::kMaxThreads) {
    throw OptionError("threads", "must be 0 (one per core).." +
                                     std::to_string(limits::kMaxThreads) + ", got " +
                                     std::to_string(threads));
  }
}

double dot_diameter_for_count(double ink, double count) {
  return std::sqrt(4.0 * ink / (std::numbers::pi * count));
}

int count_for_dot_diameter(double ink, double diameter) {
  if (!(diameter > 0.0) || !std::isfinite(diameter)) {
    throw OptionError("dot_diameter", "must be a positive number");
  }
  const double n = std::round(ink / (std::numbers::pi * diameter * diameter / 4.0));
  if (n > static_cast<double>(limits::kMaxPoints)) {
    throw OptionError("dot_diameter",
                      "too small: more than " + std::to_string(limits::kMaxPoints) + " dots");
  }
  return std::max(1, static_cast<int>(n));
}

}  // namespace scribble
