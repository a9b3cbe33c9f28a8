// bench_pipeline [--all] [--default-allocator] [row ...]: the jobs real plots bring (issue 16),
// each in a fresh process (peak RSS per row): A4 with a 0.3 mm pen (tsp), A3 landscape with a
// 0.5 mm pen (voronoi, delaunay), tsp at 160,000 points, 1,000,000-point TSP art (--all: with
// --calibrate 0 and the default), and 100,000 stipples. The allocator keeps freed memory, as
// in the CLI (scribble/allocator.hpp), unless --default-allocator. Per row: the point count, wall
// time split by stage (from the progress callback: time after a stage reports 1.0 counts as
// "other": equal ink, calibration checks, plot), renders done, peak RSS, ink ratio, and gamma and
// MAE at 2h from evaluate() (darkness in the default tone space, linear light), and for one-stroke
// styles the tour's proper self-crossings (there should be none). Rows can be picked by name.
#include "scribble/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "scribble/allocator.hpp"
#include "scribble/evaluate.hpp"
#include "support/crossings.hpp"
#include "support/images.hpp"
#include "support/process.hpp"

namespace {

using namespace scribble;
using Clock = std::chrono::steady_clock;

// Wall time per stage from the progress callback.
struct StageClock {
  std::map<std::string, double> seconds;
  std::string current = "other";
  Clock::time_point last = Clock::now();
  int renders = 0;

  bool on(const Progress& p) {
    const auto now = Clock::now();
    seconds[current] += std::chrono::duration<double>(now - last).count();
    last = now;
    std::string stage(p.stage.substr(0, p.stage.find(' ')));  // "stipple 2/3" -> "stipple"
    if (stage != current && (stage == "stipple" || (stage == "connect" && renders == 0))) {
      ++renders;  // a render starts with its stippling (or its connection, for points given)
    }
    current = p.fraction >= 1.0 ? "other" : stage;
    return true;
  }
  double total() const {
    double t = 0.0;
    for (const auto& [name, s] : seconds) t += s;
    return t;
  }
  double of(const std::string& name) const {
    const auto it = seconds.find(name);
    return it == seconds.end() ? 0.0 : it->second;
  }
};

struct Job {
  std::string name;
  std::string image;          // a ../shared/images file
  int width = 0, height = 0;  // > 0: resampled to this size
  RenderOptions options;
  bool heavy = false;         // only with --all
  bool stipple_only = false;  // stipple() alone: the Voronoi evenness of the cells
};

RenderOptions on_page(Style style, const char* page, bool landscape, double pen_mm) {
  RenderOptions o;
  o.connect.style = style;
  o.plot.page = parse_page(page, landscape);
  o.plot.pen_width_mm = pen_mm;
  return o;
}

RenderOptions with_points(Style style, int n, int passes) {
  RenderOptions o;
  o.connect.style = style;
  o.stipple.count = n;
  o.calibration.passes = passes;
  return o;
}

void run(const Job& job) {
  Image image = load_image(bench::shared_image(job.image));
  if (job.width > 0) image = bench::resized(image, job.width, job.height);
  StageClock clock;
  RenderOptions o = job.options;
  o.progress = [&clock](const Progress& p) { return clock.on(p); };
  const auto t0 = Clock::now();
  if (job.stipple_only) {
    StippleOptions so = o.stipple;
    so.progress = o.progress;
    const StippleResult s = stipple(darkness(image), so);
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf(
        "| %-24s | %4dx%-4d | %8zu | %7.1f | %7.1f | %6s | %6s | %3d | %7.0f | %18s | %9s |\n",
        job.name.c_str(), image.width, image.height, s.points.size(), wall, clock.of("stipple"),
        "-", "-", 1, bench::peak_rss_mb(bench::usage()),
        ("Voronoi " + std::to_string(s.voronoi_spread).substr(0, 6)).c_str(), "-");
    return;
  }
  const RenderResult r = render(image, o);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double rss = bench::peak_rss_mb(bench::usage());
  EvalOptions eo;
  eo.point_count = r.count;
  const ToneReport t = evaluate(r.drawing, darkness(image), eo);
  char tone[64];
  std::snprintf(tone, sizeof tone, "%.3f / %.3f / %.4f", r.ink.measured_ratio, t.per_sigma[1].gamma,
                t.per_sigma[1].mae);
  const std::string crossings = style_info(o.connect.style).one_stroke
                                    ? std::to_string(bench::count_crossings(r.drawing))
                                    : "-";
  std::printf(
      "| %-24s | %4dx%-4d | %8d | %7.1f | %7.1f | %6.1f | %6.1f | %3d | %7.0f | %18s | %9s |\n",
      job.name.c_str(), image.width, image.height, r.count, wall, clock.of("stipple"),
      clock.of("tour") + clock.of("connect"),
      wall - clock.of("stipple") - clock.of("tour") - clock.of("connect"), clock.renders, rss, tone,
      crossings.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  bool all = false, keep_freed = true;
  std::vector<std::string> picked;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--default-allocator") {
      keep_freed = false;
    } else if (a == "--all") {
      all = true;
    } else {
      picked.push_back(a);
    }
  }
  std::vector<Job> jobs;
  jobs.push_back({"a4-0.3mm-tsp", "camera.png", 0, 0, on_page(Style::kTsp, "a4", false, 0.3)});
  jobs.push_back(
      {"a3l-0.5mm-voronoi", "camera.png", 0, 0, on_page(Style::kVoronoi, "a3", true, 0.5)});
  jobs.push_back(
      {"a3l-0.5mm-delaunay", "camera.png", 0, 0, on_page(Style::kDelaunay, "a3", true, 0.5)});
  jobs.push_back({"tsp-160k", "camera.png", 0, 0, with_points(Style::kTsp, 160000, 2)});
  jobs.push_back(
      {"tsp-1M-cal0", "retina.jpg", 2000, 1750, with_points(Style::kTsp, 1000000, 0), true});
  jobs.push_back({"tsp-1M", "retina.jpg", 2000, 1750, with_points(Style::kTsp, 1000000, 2), true});
  Job stipples{"stipple-100k", "camera.png", 0, 0, with_points(Style::kStipples, 100000, 0)};
  stipples.stipple_only = true;
  jobs.push_back(stipples);

  // As the CLI does (scribble/allocator.hpp), unless --default-allocator.
  const bool kept = keep_freed && keep_freed_memory();
  std::printf(
      "bench_pipeline: render() with default settings unless stated; wall s by stage; %s\n",
      kept ? "allocator keeps freed memory (as the CLI)" : "the C library's allocator defaults");
  std::printf(
      "| job | image | points | wall s | stipple s | tour s | other s | renders | peak RSS MB | "
      "ink / gamma(2h) / MAE(2h) | crossings |\n");
  std::printf("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: |\n");
  for (const Job& job : jobs) {
    const bool chosen = picked.empty()
                            ? (all || !job.heavy)
                            : std::find(picked.begin(), picked.end(), job.name) != picked.end();
    if (chosen) bench::run_isolated(job.name.c_str(), [&] { run(job); });
  }
  return 0;
}
