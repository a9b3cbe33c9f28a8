// scribble evaluate: how faithfully a rendering (a scribble SVG) reproduces a photo's tone.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "scribble/density.hpp"
#include "scribble/evaluate.hpp"
#include "scribble/svg_read.hpp"

namespace scribble::cli {

namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string json_number(double v) { return std::isfinite(v) ? fmt("%.9g", v) : "null"; }

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      out += fmt("\\u%04x", u);
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void print_json(const ToneReport& r, const std::string& input, const std::string& rendering) {
  std::string s =
      "{\"input\": " + json_string(input) + ", \"rendering\": " + json_string(rendering);
  s += ", \"width\": " + std::to_string(r.width) + ", \"height\": " + std::to_string(r.height);
  s += ", \"target_ink\": " + json_number(r.target_ink);
  s += ", \"rendered_ink\": " + json_number(r.rendered_ink);
  s += ", \"ink_ratio\": " + json_number(r.ink_ratio);
  s += ", \"point_count\": " + std::to_string(r.point_count);
  s += ", \"spacing\": " + json_number(r.spacing) + ",\n \"sigmas\": [";
  for (std::size_t i = 0; i < r.per_sigma.size(); ++i) {
    const SigmaReport& q = r.per_sigma[i];
    s += std::string(i ? ",\n  " : "\n  ") + "{\"sigma\": " + json_number(q.sigma);
    s += ", \"mae\": " + json_number(q.mae) + ", \"rmse\": " + json_number(q.rmse);
    s += ", \"psnr\": " + json_number(q.psnr) + ", \"ssim\": " + json_number(q.ssim);
    s += ", \"gamma\": " + json_number(q.gamma) +
         ", \"gamma_offset\": " + json_number(q.gamma_offset);
    s += ", \"fit_r2\": " + json_number(q.fit_r2) + ", \"fit_bins\": " + std::to_string(q.fit_bins);
    s += ", \"curve\": [";
    for (std::size_t k = 0; k < q.curve.size(); ++k) {
      const ToneBin& b = q.curve[k];
      s += std::string(k ? ", " : "") + "{\"lo\": " + json_number(b.lo) +
           ", \"hi\": " + json_number(b.hi) + ", \"count\": " + std::to_string(b.count) +
           ", \"target\": " + json_number(b.target_mean) +
           ", \"rendered\": " + json_number(b.rendered_mean) + "}";
    }
    s += "]}";
  }
  s += "\n ]";
  if (!r.patches.empty()) {
    s += ",\n \"patches\": [";
    for (std::size_t k = 0; k < r.patches.size(); ++k) {
      const PatchTone& p = r.patches[k];
      s += std::string(k ? ", " : "") + "{\"target\": " + json_number(p.target) +
           ", \"rendered\": " + json_number(p.rendered) +
           ", \"pixels\": " + std::to_string(p.pixels) + "}";
    }
    s += "],\n \"patch_fit\": {\"gamma\": " + json_number(r.patch_fit.gamma) +
         ", \"offset\": " + json_number(r.patch_fit.offset) +
         ", \"r2\": " + json_number(r.patch_fit.r2) +
         ", \"points\": " + std::to_string(r.patch_fit.points) + "}";
  }
  s += "}\n";
  std::cout << s;
}

void print_table(const ToneReport& r, const std::string& input, const std::string& rendering,
                 bool estimated_n) {
  std::cout << "target    " << input << " (" << r.width << "x" << r.height << ")\n"
            << "rendering " << rendering << "\n"
            << "ink       target " << fmt("%.1f", r.target_ink) << "  rendered "
            << fmt("%.1f", r.rendered_ink) << "  ratio " << fmt("%.4f", r.ink_ratio) << "\n";
  if (r.point_count > 0) {
    std::cout << "spacing   h = " << fmt("%.3f", r.spacing) << " px for n = " << r.point_count
              << (estimated_n ? " (distinct vertices + dots of the drawing)" : "") << "\n";
  }
  std::cout << "\n   sigma      MAE     RMSE  PSNR dB     SSIM    gamma  fit bins\n";
  for (const SigmaReport& q : r.per_sigma) {
    std::cout << fmt("%8.3f", q.sigma) << fmt(" %8.5f", q.mae) << fmt(" %8.5f", q.rmse)
              << (std::isfinite(q.psnr) ? fmt(" %8.2f", q.psnr) : "      inf")
              << fmt(" %8.5f", q.ssim)
              << (std::isfinite(q.gamma) ? fmt(" %8.4f", q.gamma) : "      n/a")
              << fmt(" %9.0f", q.fit_bins) << "\n";
  }
  if (!r.patches.empty()) {
    std::cout << "\npatches (unblurred coverage inside each patch)\n  target rendered   pixels\n";
    for (const PatchTone& p : r.patches) {
      std::cout << fmt("%8.3f", p.target) << fmt(" %8.4f", p.rendered)
                << fmt(" %8.0f", static_cast<double>(p.pixels)) << "\n";
    }
    std::cout << "gamma over the patches "
              << (std::isfinite(r.patch_fit.gamma) ? fmt("%.4f", r.patch_fit.gamma) : "n/a")
              << " (R^2 " << fmt("%.4f", r.patch_fit.r2) << ", " << r.patch_fit.points
              << " patches)\n";
  }
  for (const SigmaReport& q : r.per_sigma) {
    std::cout << "\ntone curve at sigma " << fmt("%.3f", q.sigma)
              << " (bins of blurred target darkness)\n"
              << "bin          pixels   target rendered\n";
    for (const ToneBin& b : q.curve) {
      std::cout << fmt("%4.2f", b.lo) << "-" << fmt("%4.2f", b.hi)
                << fmt(" %9.0f", static_cast<double>(b.count));
      if (b.count > 0) {
        std::cout << fmt(" %8.4f", b.target_mean) << fmt(" %8.4f", b.rendered_mean);
      }
      std::cout << "\n";
    }
  }
}

}  // namespace

Runner add_evaluate_command(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand(
      "evaluate", "Measure how well a rendering (scribble SVG) reproduces the input's tone");
  cmd->footer(
      "Rasterises RENDERING as ink coverage on INPUT's pixel grid, blurs coverage and the\n"
      "input's darkness with the same Gaussian, and reports the ink ratio, MAE, RMSE, PSNR,\n"
      "SSIM, the tone curve and the tone exponent gamma (pixel-weighted fit of r = e^b d^gamma).\n"
      "Default sigmas: 1x and 2x the mean point spacing h = sqrt(W H / n); n from --points,\n"
      "else the drawing's distinct vertices plus dots. See docs/evaluate.md.\n\n"
      "Examples:\n"
      "  scribble evaluate photo.png out.svg\n"
      "  scribble evaluate out.svg            # against the built-in sample\n"
      "  scribble evaluate photo.png out.svg --points 10000 --json > tone.json\n"
      "  scribble evaluate chart.png out.svg --sigma 2 4 8\n"
      "  scribble chart --kind patches -o p.png && scribble render p.png -o p.svg &&\n"
      "    scribble evaluate p.png p.svg --patches");
  struct Args {
    std::vector<std::string> files;  // [INPUT] RENDERING
    std::string input, rendering;
    EvalOptions eval;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("INPUT RENDERING", args->files,
                  "The original image (PNG, JPEG, PNM; default: the built-in sample) and an SVG "
                  "written by scribble")
      ->required()
      ->expected(1, 2);
  cmd->add_option("--sigma", args->eval.sigmas, "Blur sigmas in input pixels (several allowed)")
      ->expected(1, 64);
  cmd->add_option("--points", args->eval.point_count,
                  "Point count n for the default sigmas (spacing h = sqrt(W H / n))");
  cmd->add_option("--bins", args->eval.bins, "Tone-curve bins (default 16)");
  cmd->add_option("--supersample", args->eval.supersample,
                  "Rasteriser samples per pixel side (default 4)");
  cmd->add_flag("--patches", args->eval.patches,
                "INPUT is a patches chart: also measure each patch and fit gamma to them");
  cmd->add_flag("--json", args->json, "Print the report as JSON on stdout");
  return [cmd, args, &global] {
    if (!cmd->parsed()) return;
    args->eval.validate();
    args->eval.progress = progress_bar(global);
    const bool estimated_n = args->eval.sigmas.empty() && args->eval.point_count == 0;
    args->input = args->files.size() == 2 ? args->files[0] : "";
    args->rendering = args->files.back();
    const Image image = load_input(args->input, global);
    check_memory(global, image.width, image.height, 0.0);
    const Drawing drawing = source_drawing(read_svg_file(args->rendering));
    const ToneReport report = evaluate(drawing, darkness(image), args->eval);
    const std::string target = args->input.empty() ? "built-in sample" : args->input;
    if (args->json) {
      print_json(report, target, args->rendering);
    } else {
      print_table(report, target, args->rendering, estimated_n);
    }
  };
}

}  // namespace scribble::cli
