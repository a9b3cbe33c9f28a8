// scribble chart: synthetic test images (ramp, flat patches) for measuring the tone law.
#include <cmath>

#include "cli.hpp"
#include "scribble/chart.hpp"

namespace scribble::cli {

Runner add_chart_command(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand("chart", "Write a synthetic test chart as an 8-bit grey PNG");
  cmd->footer(
      "ramp:    darkness rises linearly from 0 (left) to 1 (right).\n"
      "patches: 4 x 4 flat patches of darkness 0.05, 0.11, ..., 0.95 (row by row) on white.\n\n"
      "Examples:\n"
      "  scribble chart -o ramp.png\n"
      "  scribble chart -o patches.png --kind patches --width 800 --height 800");
  struct Args {
    std::string output, kind = "ramp";
    int width = 512, height = 512;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("-o,--output", args->output, "Output PNG path, or - for stdout")->required();
  cmd->add_option("--kind", args->kind, "ramp (default) or patches");
  cmd->add_option("--width", args->width, "Width in pixels (default 512)");
  cmd->add_option("--height", args->height, "Height in pixels (default 512)");
  return [cmd, args, &global] {
    if (!cmd->parsed()) return;
    const ChartKind kind = parse_chart_kind(args->kind);
    const Image chart = make_chart(kind, args->width, args->height);
    std::vector<std::uint8_t> grey8(chart.grey.size());
    for (std::size_t i = 0; i < grey8.size(); ++i) {
      grey8[i] = static_cast<std::uint8_t>(std::lround(255.0f * chart.grey[i]));
    }
    write_grey_png(grey8, chart.width, chart.height, args->output);
    summary(global, "wrote " + args->output + " (" + std::string(chart_kind_name(kind)) + ", " +
                        std::to_string(chart.width) + "x" + std::to_string(chart.height) + ")");
  };
}

}  // namespace scribble::cli
