// scribble tsp: solve a TSPLIB instance with the library's tour solver (for benchmarking it
// against other solvers) and optionally write the tour as a TSPLIB .tour file.
#include <cinttypes>
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "scribble/error.hpp"
#include "scribble/tsp.hpp"

namespace scribble::cli {

Runner add_tsp_command(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand(
      "tsp", "Solve a TSPLIB instance (NODE_COORD_SECTION) and print the tour length");
  cmd->footer(
      "Prints 'NAME: n cities, length L (TYPE), S s, K kicks' on stdout (stderr when the tour\n"
      "goes to stdout). The length is under the file's own EDGE_WEIGHT_TYPE, one of\n" +
      edge_weight_list() +
      ".\nWith --kicks K the tour depends only on (file, seed, K), on any number of threads. A "
      "timed\n"
      "run on one thread below 50,000 cities is reproduced by --kicks K --threads 1. On two, a\n"
      "timed run kicks two chains at once, merged every second (below 50,000 cities), or two\n"
      "halves of the instance (from 50,000), each stopping on the clock, so --kicks K gives\n"
      "another tour of the same kind.\n\n"
      "Examples:\n"
      "  scribble tsp pr2392.tsp --time 1\n"
      "  scribble tsp usa13509.tsp --time 10 --seed 7 -o usa13509.tour\n"
      "  scribble tsp pr2392.tsp --kicks 20000 --time 1000 -o -");
  struct Args {
    std::string input, output;
    TourOptions tour;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FILE", args->input, "TSPLIB .tsp file")->required();
  cmd->add_option("--time", args->tour.time_limit,
                  "Time budget in seconds for the whole solve (default 1)");
  add_seed_option(*cmd, args->tour.seed, "Random seed of the kicks (default 1)");
  cmd->add_option("--kicks", args->tour.max_kicks,
                  "Stop after this many kicks (default -1: only the time budget)");
  cmd->add_option("-o,--output", args->output,
                  "Write the tour as a TSPLIB .tour file (- = stdout)");
  cmd->add_option("--threads", args->tour.threads,
                  "Threads (default 0: one per core); on two, a timed run's tour depends on it");
  return [cmd, args, &global] {
    if (!cmd->parsed()) return;
    args->tour.validate();
    const TsplibProblem problem = read_tsplib(args->input);
    args->tour.progress = progress_bar(global);
    const TourResult r = solve_tsplib(problem, args->tour);
    const std::int64_t length = tour_length(problem, r.order);
    const std::string type(edge_weight_name(problem.weight_type));
    char line[256];
    std::snprintf(line, sizeof line,
                  "%zu cities, length %" PRId64 " (%s), %.2f s, %" PRId64 " kicks",
                  problem.points.size(), length, type.c_str(), r.seconds, r.kicks);
    if (!args->output.empty()) {
      write_tsplib_tour(args->output, problem.name + ".tour", r.order,
                        "scribble tsp, length " + std::to_string(length));
    }
    if (args->output == "-") {
      if (!global.quiet) std::cerr << problem.name << ": " << line << '\n';
    } else {
      std::cout << problem.name << ": " << line << '\n';
      if (!args->output.empty()) summary(global, "wrote " + args->output);
    }
  };
}

}  // namespace scribble::cli
