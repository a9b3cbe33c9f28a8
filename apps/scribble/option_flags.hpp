// The one table from library option fields to command-line flags: the library names the field
// at fault (OptionError), the CLI reports the flag a user typed.
#pragma once

#include <span>
#include <string_view>

namespace scribble::cli {

struct OptionFlag {
  std::string_view field;    // as in OptionError::field(), e.g. "max_iterations"
  std::string_view flag;     // e.g. "--iterations"
  std::string_view command;  // a command that has the flag (for the help-text test)
};
std::span<const OptionFlag> option_flags();

// The flag for `field`, or `field` itself when no flag sets it.
std::string_view flag_for_field(std::string_view field);

}  // namespace scribble::cli
