#include "render_job.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <vector>

#include "plot_options.hpp"
#include "render_args.hpp"
#include "scribble/error.hpp"
#include "scribble/evaluate.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/plot.hpp"
#include "scribble/style.hpp"
#include "scribble/write.hpp"

namespace scribble::studio {
namespace {

constexpr std::array<ResultFile, 7> kFiles{{
    {"result.svg", "image/svg+xml", true},
    {"result.pdf", "application/pdf", true},
    {"result.png", "image/png", true},
    {"result.hpgl", "application/vnd.hp-hpgl", true},
    {"result.gcode", "text/x-gcode", true},
    {"preview.svg", "image/svg+xml", false},
    {"blur.png", "image/png", false},
}};

// The writers note the one temporary file they have open for the CLI's signal handler
// (core/output_file.hpp): one write at a time.
std::mutex g_write;

// JSON has no NaN or infinity: those are null.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// The blurred photo (left) and the blurred drawing (right), grey, as evaluate() compares them.
void write_blur_comparison(const RenderResult& r, const Image& image, double sigma,
                           const std::string& path) {
  const int w = image.width, h = image.height, gap = std::max(2, w / 64);
  const DensityMap target = darkness(image, r.tone_space);
  const Coverage cov = rasterize_on_grid(r.drawing, w, h);
  const std::vector<double> a = gaussian_blur(target.values(), w, h, sigma);
  const std::vector<double> b =
      gaussian_blur(std::vector<double>(cov.ink.begin(), cov.ink.end()), w, h, sigma);
  const int width = 2 * w + gap;
  std::vector<std::uint8_t> grey(static_cast<std::size_t>(width) * h, 255);
  auto grey8 = [](double d) {
    return static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - std::clamp(d, 0.0, 1.0))));
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const std::size_t row = static_cast<std::size_t>(y) * width;
      grey[row + x] = grey8(a[i]);
      grey[row + w + gap + x] = grey8(b[i]);
    }
  }
  write_grey_png(grey, width, h, path);
}

nlohmann::json tone_json(const ToneReport& t) {
  nlohmann::json sigmas = nlohmann::json::array();
  for (const SigmaReport& s : t.per_sigma) {
    nlohmann::json curve = nlohmann::json::array();
    for (const ToneBin& b : s.curve) {
      if (b.count == 0) continue;
      curve.push_back({number(b.target_mean), number(b.rendered_mean), b.count});
    }
    sigmas.push_back({{"sigma", s.sigma},
                      {"gamma", number(s.gamma)},
                      {"mae", number(s.mae)},
                      {"psnr", number(s.psnr)},
                      {"ssim", number(s.ssim)},
                      {"curve", curve}});
  }
  return {{"ink_ratio", number(t.ink_ratio)}, {"spacing", t.spacing}, {"sigmas", sigmas}};
}

nlohmann::json plot_json(const PlotResult& p, const std::string& summary) {
  return {
      {"pen_lifts", p.after.strokes},         {"pen_lifts_lower_bound", p.after.stroke_lower_bound},
      {"pen_lifts_before", p.before.strokes}, {"drawn_mm", p.after.drawn_length},
      {"travel_mm", p.after.travel_length},   {"travel_before_mm", p.before.travel_length},
      {"minutes", p.seconds / 60.0},          {"summary", summary}};
}

// `progress` for one phase of the job: its fraction mapped onto [lo, hi] of the whole job.
ProgressCallback phase(const ProgressCallback& progress, double lo, double hi) {
  return [progress, lo, hi](const Progress& p) {
    Progress whole = p;
    whole.job = lo + (hi - lo) * std::clamp(p.job >= 0.0 ? p.job : p.fraction, 0.0, 1.0);
    return progress(whole);
  };
}

}  // namespace

Outcome::~Outcome() {
  std::error_code ignored;
  if (!dir.empty()) std::filesystem::remove_all(dir, ignored);
}

std::span<const ResultFile> result_files() { return kFiles; }

const ResultFile* find_result_file(std::string_view name) {
  for (const ResultFile& f : kFiles) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

Work render_work(std::shared_ptr<JobInput> in) {
  return [in](const ProgressCallback& progress) -> std::shared_ptr<const Outcome> {
    auto out = std::make_shared<Outcome>();
    std::error_code error;
    if (!std::filesystem::create_directory(in->dir, error)) {
      throw Error("studio", "cannot create a folder for the job's files: " + error.message());
    }
    out->dir = in->dir;  // removed with the outcome, also when this job fails
    const auto start = std::chrono::steady_clock::now();
    RenderOptions ro = in->request.options;
    ro.progress = phase(progress, 0.0, 0.9);
    const RenderResult r = render(in->image, ro);
    const ToneReport tone = cli::evaluate_render(r, in->image, phase(progress, 0.9, 0.95));
    const ProgressCallback writing = phase(progress, 0.95, 1.0);
    const std::string dir = in->dir + "/";
    const cli::PlotArgs& plot = in->request.args->plot;
    std::string plot_line;
    {
      std::lock_guard lock(g_write);
      write_drawing(r.drawing, dir + "preview.svg", Format::kSvg);
      const double sigma = tone.per_sigma.empty() ? 0.0 : tone.per_sigma.front().sigma;
      write_blur_comparison(r, in->image, sigma, dir + "blur.png");
    }
    const Format formats[] = {Format::kSvg, Format::kPdf, Format::kPng, Format::kHpgl,
                              Format::kGcode};
    for (std::size_t k = 0; k < std::size(formats); ++k) {
      report_progress(writing, "write", static_cast<double>(k) / std::size(formats));
      std::lock_guard lock(g_write);
      const std::string line =
          cli::write_plot(r.plot, plot, dir + std::string(kFiles[k].name), formats[k], in->global);
      if (formats[k] == Format::kSvg) plot_line = line;
    }
    const double mm = plot_mm_per_unit(in->image.width, in->image.height, ro.plot);
    const bool dots = style_info(ro.connect.style).family == StyleFamily::kDots;
    const nlohmann::json report = {
        {"style", style_name(ro.connect.style)},
        {"points", r.count},
        {"preprocessed", r.preprocessed},
        {dots ? "dot_diameter_mm" : "line_width_mm", r.ink.width * mm},
        {"ink_ratio", number(r.ink.measured_ratio)},
        {"image", {{"width", in->image.width}, {"height", in->image.height}}},
        {"plot", plot_json(r.plot, plot_line)},
        {"tone", tone_json(tone)},
        {"seconds", cli::seconds_since(start)},
    };
    out->report = report.dump();
    out->stem = "scribble-" + std::string(style_name(ro.connect.style));
    return out;
  };
}

}  // namespace scribble::studio
