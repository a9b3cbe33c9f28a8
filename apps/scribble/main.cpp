// scribble: photographs to plotter line art with the tone right.
// Thin CLI: parse, build options, call the library, print one-line errors (exit 2).
#include <CLI/CLI.hpp>
#include <iostream>
#include <vector>

#include "cli.hpp"
#include "core/output_file.hpp"
#include "option_flags.hpp"
#include "scribble/allocator.hpp"
#include "scribble/error.hpp"
#include "signals.hpp"
#include "suggest.hpp"

int main(int argc, char** argv) {
  using namespace scribble::cli;
  CLI::App app{
      "scribble: turn a photograph into line art a pen plotter can draw, with the tone right"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("scribble ") + SCRIBBLE_VERSION);
  GlobalOptions global;
  app.add_flag("-q,--quiet", global.quiet, "No summary or progress on stderr")->configurable();
  app.add_option("--max-pixels", global.max_pixels, "Refuse input images with more pixels")
      ->check(positive_integer);
  app.add_option("--max-memory", global.max_memory,
                 "Refuse jobs whose memory estimate exceeds this (default 16G; K, M, G suffixes)");
  app.footer(
      "Examples:\n"
      "  scribble preprocess -o pre.png          # tone pre-processing of the built-in sample\n"
      "  scribble stipple -o dots.svg -n 10000   # equal-ink stipples of the sample\n"
      "  scribble render -o tsp.svg --style tsp  # TSP art of the sample\n"
      "Run 'scribble COMMAND --help' for a command's options.");
  std::vector<Runner> runners{
      add_preprocess_command(app, global), add_stipple_command(app, global),
      add_connect_command(app, global),    add_render_command(app, global),
      add_tsp_command(app, global),        add_evaluate_command(app, global),
      add_chart_command(app, global),      add_stats_command(app, global),
      add_studio_command(app, global)};
  // Global flags are accepted after the subcommand too.
  for (auto* sub : app.get_subcommands({})) sub->fallthrough();

  guard_standard_streams();
  install_signal_handlers();
  scribble::keep_freed_memory();  // big jobs re-fault their diagrams' memory otherwise
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      std::cerr << "scribble: usage: " << printable(usage_message(app, e)) << " (see --help)\n";
      return 2;
    }
    for (auto& run : runners) run();
    finish_stdout();
    return 0;
  } catch (const scribble::OptionError& e) {
    stop_watchdog();
    std::cerr << "scribble: " << flag_for_field(e.field()) << ": " << printable(e.reason()) << '\n';
  } catch (const scribble::Error& e) {
    stop_watchdog();
    std::cerr << "scribble: " << printable(e.what()) << '\n';
  } catch (const std::bad_alloc&) {
    std::cerr << "scribble: memory: out of memory (try a smaller image or fewer points)\n";
  } catch (const std::exception& e) {
    std::cerr << "scribble: internal error: " << printable(e.what()) << '\n';
  }
  scribble::detail::remove_pending_output();
  return 2;
}
