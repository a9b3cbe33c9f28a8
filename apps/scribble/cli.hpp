// Shared pieces of the command-line tool: each subcommand registers itself on the CLI11 app
// and runs after parsing. Errors are scribble::Error, printed by main() as one line.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "scribble/density.hpp"
#include "scribble/image.hpp"
#include "scribble/preprocess.hpp"
#include "scribble/progress.hpp"

namespace scribble::cli {

struct GlobalOptions {
  bool quiet = false;
  std::size_t max_pixels = kDefaultMaxPixels;
  std::string max_memory = "16G";  // refuse jobs whose memory estimate is larger
};

using Runner = std::function<void()>;

// Each command file (cmd_<name>.cpp) defines one of these; main() calls them all.
Runner add_preprocess_command(CLI::App& app, const GlobalOptions& global);
Runner add_stipple_command(CLI::App& app, const GlobalOptions& global);
Runner add_connect_command(CLI::App& app, const GlobalOptions& global);
Runner add_render_command(CLI::App& app, const GlobalOptions& global);
Runner add_tsp_command(CLI::App& app, const GlobalOptions& global);
Runner add_evaluate_command(CLI::App& app, const GlobalOptions& global);
Runner add_chart_command(CLI::App& app, const GlobalOptions& global);
Runner add_stats_command(CLI::App& app, const GlobalOptions& global);
Runner add_studio_command(CLI::App& app, const GlobalOptions& global);  // studio/cmd_studio.cpp

// --contrast and --exponent on `cmd` (shared by every command that pre-processes).
void add_preprocess_options(CLI::App& cmd, PreprocessOptions& tone, std::string& contrast_text);
// "inf", "" or a number; throws Error("--contrast", ...) otherwise.
double parse_contrast(const std::string& text);

// Loads INPUT, or the built-in sample image when `path` is empty (with its colour: Image::rgb).
Image load_input(const std::string& path, const GlobalOptions& global, bool keep_colour = false);

// "16G", "512M", "2048K" (also KiB, MiB, GiB) or plain bytes; throws Error(flag, ...) otherwise.
double parse_bytes(const std::string& text, const std::string& flag);

// Throws Error("memory", ...) naming --max-memory when estimate_memory(width, height, points)
// exceeds the budget.
void check_memory(const GlobalOptions& global, int width, int height, double points);

// Throws Error("memory", ...) naming --max-memory when `bytes` (what `job` needs, e.g. "this
// 19867x28087 preview") exceed the budget.
void check_bytes(const GlobalOptions& global, double bytes, const std::string& job);

// Prints a one-line summary on stderr unless quiet.
void summary(const GlobalOptions& global, const std::string& line);

// A progress bar on stderr when it is a terminal and not quiet; also the SIGINT check.
ProgressCallback progress_bar(const GlobalOptions& global);

// `text` as one line of printable text: control characters, C1 controls and bytes that are
// not UTF-8 are shown as \xNN escapes, so untrusted names and contents cannot drive the
// terminal or break the one-line message.
std::string printable(std::string_view text);

// CLI11 validator: a positive integer (returns the error text, "" when valid).
std::string positive_integer(const std::string& text);

// --seed on `cmd`: an integer 0..2^64-1, anything else is an Error naming --seed.
void add_seed_option(CLI::App& cmd, std::uint64_t& seed, const std::string& help);
// --threads for StippleOptions::threads.
void add_threads_option(CLI::App& cmd, int& threads);
// Help texts of the tsp style's --kicks and --time, with ConnectOptions' defaults.
std::string kicks_default_help();
std::string tour_time_default_help();
// --tone-space into `tone_space` (empty: not given); `more` follows the help text's default.
void add_tone_space_option(CLI::App& cmd, std::string& tone_space, const std::string& more);
// The tone space such a flag names; nullopt when it was not given.
std::optional<ToneSpace> tone_space_flag(const std::string& tone_space);

// Flushes standard output; throws Error("stdout", ...) when what was printed did not arrive.
void finish_stdout();

// Seconds since `start`.
double seconds_since(std::chrono::steady_clock::time_point start);

}  // namespace scribble::cli
