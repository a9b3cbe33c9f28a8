// A studio job's options: JSON named as the CLI's flags ({"style": "tsp", "points": 2000}),
// turned into those flags and parsed by the render command's own code (render_args.hpp), so
// the studio and the CLI map names to the library in one place.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "render_args.hpp"

namespace scribble::studio {

struct RenderRequest {
  std::unique_ptr<CLI::App> app;  // the parsed flags, which the write options read
  std::unique_ptr<cli::RenderArgs> args;
  RenderOptions options;           // checked; no progress callback
  std::vector<std::string> flags;  // as parsed, e.g. "--points" "2000"
};

// Parses a JSON object of options. Throws Error naming the option ("points: ...") for JSON
// that is not an object, unknown names (with the closest known one), values of the wrong kind
// and every value the CLI refuses. Each job runs on one core: "threads" is refused.
RenderRequest parse_request(const std::string& json);

// The command that renders the same drawing: `scribble render [INPUT] -o OUTPUT FLAGS...`,
// with arguments shell-quoted; INPUT omitted for the built-in sample (`input` empty).
std::string command_line(const RenderRequest& request, const std::string& input,
                         const std::string& output);

}  // namespace scribble::studio
