// "Did you mean" for the command line: a mistyped command or long option after a CLI11 parse
// error, answered with the closest name the app knows (scribble::closest_name).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace scribble::cli {

// The usage error to print for `error`, thrown by app.parse(): when a word left over is an
// unknown command or long option, "unknown command 'rendr', did you mean 'render'?" (or
// "unknown option '--pen-widht', did you mean '--pen-width'?"); CLI11's own text otherwise.
std::string usage_message(const CLI::App& app, const CLI::ParseError& error);

}  // namespace scribble::cli
