// scribble evaluate: how faithfully a rendering (a scribble SVG) reproduces a photo's tone.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "scribble/colour.hpp"
#include "scribble/density.hpp"
#include "scribble/error.hpp"
#include "scribble/evaluate.hpp"
#include "scribble/evaluate_colour.hpp"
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

void print_json(const ToneReport& r, const std::string& input, const std::string& rendering,
                ToneSpace space) {
  std::string s =
      "{\"input\": " + json_string(input) + ", \"rendering\": " + json_string(rendering);
  s += ", \"tone_space\": " + json_string(std::string(tone_space_name(space)));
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
                 bool estimated_n, const std::string& tone_space) {
  std::cout << "target    " << input << " (" << r.width << "x" << r.height << ")\n"
            << "rendering " << rendering << "\n"
            << "darkness  " << tone_space << "\n"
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

// The pen of each of a file's inks (its paint as the pen's name and colour); Error(rendering,
// ...) for a paint that is not a colour parse_pens knows.
std::vector<Pen> ink_pens(const SvgFile& file, const std::string& rendering) {
  std::vector<Pen> pens;
  for (const SvgInk& ink : file.inks) {
    try {
      pens.push_back(parse_pens(ink.paint).front());
    } catch (const Error&) {
      throw Error(rendering, "colour '" + ink.paint + "' is not #rrggbb, #rgb or a colour name");
    }
    pens.back().name = ink.paint;
  }
  return pens;
}

bool all_black(const std::vector<Pen>& pens) {
  for (const Pen& p : pens) {
    if (p.colour.r > 0.0 || p.colour.g > 0.0 || p.colour.b > 0.0) return false;
  }
  return true;
}

// Ink k's drawing in the source frame, moved out of `file` (the files can be large).
Drawing take_source_drawing(SvgFile& file, std::size_t k) {
  Drawing& d = file.inks[k].drawing;
  return file.placement ? source_drawing(file, d) : std::move(d);
}

void print_colour(const ColourReport& r, const std::vector<InkLayer>& layers,
                  const std::vector<double>& targets, const std::string& input,
                  const std::string& rendering, int points, bool json) {
  char line[256];
  if (json) {
    std::string s =
        "{\"input\": " + json_string(input) + ", \"rendering\": " + json_string(rendering);
    s += ", \"width\": " + std::to_string(r.width) + ", \"height\": " + std::to_string(r.height);
    s += ", \"point_count\": " + std::to_string(points) +
         ", \"spacing\": " + json_number(r.spacing) + ",\n \"pens\": [";
    for (std::size_t k = 0; k < layers.size(); ++k) {
      s += std::string(k ? ", " : "") + "{\"colour\": " + json_string(layers[k].pen.name) +
           ", \"ink\": " + json_number(r.ink[k]) + ", \"target_ink\": " + json_number(targets[k]) +
           ", \"ink_ratio\": " + json_number(r.ink_ratio[k]) + "}";
    }
    s += "],\n \"sigmas\": [";
    for (std::size_t i = 0; i < r.per_sigma.size(); ++i) {
      const ColourSigmaReport& q = r.per_sigma[i];
      s += std::string(i ? ",\n  " : "\n  ") + "{\"sigma\": " + json_number(q.sigma) +
           ", \"de76_mean\": " + json_number(q.mean_de76) +
           ", \"de76_p95\": " + json_number(q.p95_de76) +
           ", \"de2000_mean\": " + json_number(q.mean_de2000) +
           ", \"de2000_p95\": " + json_number(q.p95_de2000) +
           ", \"lightness_mae\": " + json_number(q.lightness_mae) + "}";
    }
    std::cout << s << "\n ]}\n";
    return;
  }
  std::cout << "target    " << input << " (" << r.width << "x" << r.height << ")\n"
            << "rendering " << rendering << " (" << layers.size() << " pens, in colour)\n";
  if (r.spacing > 0) {
    std::cout << "spacing   h = " << fmt("%.3f", r.spacing) << " px for n = " << points << "\n";
  }
  std::cout << "\n   sigma  dE76 mean   p95  dE2000 mean   p95  L* MAE\n";
  for (const ColourSigmaReport& q : r.per_sigma) {
    std::snprintf(line, sizeof line, "%8.3f %10.2f %5.2f %12.2f %5.2f %7.2f\n", q.sigma,
                  q.mean_de76, q.p95_de76, q.mean_de2000, q.p95_de2000, q.lightness_mae);
    std::cout << line;
  }
  std::cout
      << "\npen            ink   target  ratio (target: the photo separated into these pens)\n";
  for (std::size_t k = 0; k < layers.size(); ++k) {
    std::snprintf(line, sizeof line, "%-9s %9.1f %9.1f %6.3f\n", layers[k].pen.name.c_str(),
                  r.ink[k], targets[k], r.ink_ratio[k]);
    std::cout << line;
  }
}

// A colour file measured against the photo's colour: Delta E of the blurred composite, and
// each pen's ink against what the separation of the photo into the same pens asks of it.
void evaluate_in_colour(SvgFile file, const std::vector<Pen>& pens, const Image& image,
                        const std::string& input, const std::string& rendering,
                        const EvalOptions& eval, bool json) {
  if (pens.size() > static_cast<std::size_t>(kMaxPens)) {
    throw Error(rendering, "has " + std::to_string(pens.size()) + " colours; at most " +
                               std::to_string(kMaxPens) + " pens are measured");
  }
  std::vector<InkLayer> layers;
  for (std::size_t k = 0; k < pens.size(); ++k) {
    layers.push_back({take_source_drawing(file, k), pens[k]});
  }
  file.inks.clear();
  const Separation sep = separate(image, pens);
  std::vector<double> targets;
  for (const DensityMap& c : sep.coverage) targets.push_back(c.total());
  ColourEvalOptions eo;
  eo.sigmas = eval.sigmas;
  eo.supersample = eval.supersample;
  eo.point_count = eval.point_count;
  if (eo.sigmas.empty() && eo.point_count == 0) {
    for (const InkLayer& l : layers) eo.point_count += estimate_point_count(l.drawing);
    if (eo.point_count == 0) throw Error(rendering, "the drawing is empty: give --sigma");
  }
  const ColourReport r = evaluate_colour(layers, image, targets, eo);
  print_colour(r, layers, targets, input.empty() ? "built-in sample" : input, rendering,
               eo.point_count, json);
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
      "else the drawing's distinct vertices plus dots. Darkness is taken in --tone-space if\n"
      "given, else in the one the SVG records (scribble writes it), else linear. See\n"
      "docs/evaluate.md.\n"
      "A file in colour (render --pens: inks other than black) is measured in colour: mean and\n"
      "95th-percentile Delta E (CIE76, CIEDE2000) and L* error of the blurred composite\n"
      "against the blurred photo, and each pen's ink against the photo separated into the\n"
      "file's pens (docs/colour.md).\n\n"
      "Examples:\n"
      "  scribble evaluate photo.png out.svg\n"
      "  scribble evaluate out.svg            # against the built-in sample\n"
      "  scribble evaluate photo.png out.svg --points 10000 --json > tone.json\n"
      "  scribble evaluate chart.png out.svg --sigma 2 4 8\n"
      "  scribble render photo.jpg -o cmyk.svg --pens cmyk && scribble evaluate photo.jpg "
      "cmyk.svg\n"
      "  scribble chart --kind patches -o p.png && scribble render p.png -o p.svg &&\n"
      "    scribble evaluate p.png p.svg --patches");
  struct Args {
    std::vector<std::string> files;  // [INPUT] RENDERING
    std::string input, rendering, tone_space;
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
  add_tone_space_option(*cmd, args->tone_space,
                        " when the SVG records none (it overrides one); not used in colour");
  return [cmd, args, &global] {
    if (!cmd->parsed()) return;
    args->eval.validate();
    args->eval.progress = progress_bar(global);
    const bool estimated_n = args->eval.sigmas.empty() && args->eval.point_count == 0;
    args->input = args->files.size() == 2 ? args->files[0] : "";
    args->rendering = args->files.back();
    const std::optional<ToneSpace> asked = tone_space_flag(args->tone_space);
    const Image image = load_input(args->input, global, true);  // colour, if the file is
    check_memory(global, image.width, image.height, 0.0);
    SvgFile file = read_svg_inks(args->rendering);
    const std::vector<Pen> pens = ink_pens(file, args->rendering);
    if (!all_black(pens)) {
      if (args->eval.patches) throw Error("--patches", "measures one black pen, not colour");
      return evaluate_in_colour(std::move(file), pens, image, args->input, args->rendering,
                                args->eval, args->json);
    }
    // One black pen, as one drawing (black written two ways, or no ink, is read again as one
    // pen: one width, and evaluate's own error for an empty drawing).
    Drawing drawing;
    if (pens.size() == 1) {
      drawing = take_source_drawing(file, 0);
    } else {
      file = SvgFile{};
      file = read_svg_file(args->rendering);
      drawing = source_drawing(file);
    }
    file.inks.clear();
    const ToneSpace space = asked ? *asked : file.tone_space.value_or(kDefaultToneSpace);
    const std::string space_note =
        std::string(tone_space_name(space)) + (asked             ? " (--tone-space)"
                                               : file.tone_space ? " (recorded in the file)"
                                                                 : " (the default)");
    const ToneReport report = evaluate(drawing, darkness(image, space), args->eval);
    const std::string target = args->input.empty() ? "built-in sample" : args->input;
    if (args->json) {
      print_json(report, target, args->rendering, space);
    } else {
      print_table(report, target, args->rendering, estimated_n, space_note);
    }
  };
}

}  // namespace scribble::cli
