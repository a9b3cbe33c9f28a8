// The one error type of the library. Every failure a user can cause (bad input, bad option,
// resource limit) is reported by throwing scribble::Error (OptionError for option values); the
// CLI prints it as `scribble: <what>: <why>` and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace scribble {

class Error : public std::runtime_error {
 public:
  // `what` names the thing at fault (a file, an option, a stage); `why` says what is wrong.
  Error(std::string what, std::string why)
      : std::runtime_error(what + ": " + why), what_(std::move(what)), why_(std::move(why)) {}

  const std::string& subject() const { return what_; }
  const std::string& reason() const { return why_; }

 private:
  std::string what_;
  std::string why_;
};

// A bad option value: `field` is the options struct's member as declared (e.g. "max_iterations",
// "pen_width_mm"), so every front end can name it in its own terms (the CLI maps it to a flag).
class OptionError : public Error {
 public:
  OptionError(std::string field, std::string why) : Error(std::move(field), std::move(why)) {}
  const std::string& field() const { return subject(); }
};

// Thrown when a progress callback asks a long computation to stop.
class Cancelled : public Error {
 public:
  Cancelled() : Error("interrupted", "cancelled by request") {}
};

}  // namespace scribble
