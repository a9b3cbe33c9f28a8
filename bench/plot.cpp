// Benchmark: plot-readiness of every style on camera.png at 10k points (rectangles for rd-*),
// on A4 with a 0.3 mm pen (line width fixed by the pen). Pen lifts and pen-up travel for the
// naive output (one stroke per segment, in generation order), as connected (chained
// polylines), and after optimize_strokes; the lower bound; SVG bytes per vertex and segment.
//   bench_plot [n]   (default 10000)
#include "scribble/plot.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "scribble/pipeline.hpp"
#include "scribble/write.hpp"

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

scribble::Drawing one_stroke_per_segment(const scribble::Drawing& d) {
  scribble::Drawing out = d;
  out.lines.clear();
  for (const scribble::Polyline& l : d.lines) {
    const std::size_t n = l.points.size();
    for (std::size_t i = 0; i + 1 < n; ++i)
      out.lines.push_back({{l.points[i], l.points[i + 1]}, false});
    if (l.closed && n > 2) out.lines.push_back({{l.points[n - 1], l.points[0]}, false});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace scribble;
  const int n = argc > 1 ? std::atoi(argv[1]) : 10000;
  const Image image = load_image(std::string(SCRIBBLE_SHARED_DIR) + "/images/camera.png");
  const Page a4 = parse_page("a4");
  Drawing frame;
  frame.width = image.width, frame.height = image.height;
  const double mm = page_scale(frame, a4);
  std::printf("plot benchmark: camera.png, n = %d, A4 (%.3f mm/px), 0.3 mm pen\n", n, mm);
  std::printf("%-13s %8s %8s %8s %8s %8s %9s %9s %7s %6s %6s %6s\n", "style", "segments", "naive",
              "chained", "optim", "bound", "travel0 m", "travel m", "drawn m", "ink", "B/vert",
              "B/seg");
  const std::string tmp = (std::filesystem::temp_directory_path() / "bench_plot.svg").string();
  for (const StyleInfo& info : styles()) {
    if (info.family == StyleFamily::kDots) continue;  // a line bench: the pen draws strokes
    const Style s = info.style;
    RenderOptions ro;
    ro.connect.style = s;
    ro.stipple.count = n;
    ro.ink.fixed_width = 0.3 / mm;
    ro.connect.tour.time_limit = 5.0;
    ro.plot.page = a4;
    const double t0 = now();
    const RenderResult r = render(image, ro);
    PlotOptions po;
    po.page = a4;
    po.optimize = false;
    const PlotResult naive = plot(one_stroke_per_segment(r.drawing), po);
    const PlotResult chained = plot(r.drawing, po);
    const PlotResult& best = r.plot;  // render's own plot stage: optimised on the page
    const PlotStats& after = best.after;
    WriteOptions wo;
    wo.width_mm = best.width_mm;
    write_drawing(best.drawing, tmp, Format::kSvg, wo);
    const double bytes = static_cast<double>(std::filesystem::file_size(tmp));
    std::printf("%-13s %8zu %8zu %8zu %8zu %8zu %9.1f %9.1f %7.1f %6.3f %6.1f %6.1f   (%.1f s)\n",
                std::string(style_name(s)).c_str(), after.segments, naive.after.strokes,
                chained.after.strokes, after.strokes, after.stroke_lower_bound,
                naive.after.travel_length / 1000.0, after.travel_length / 1000.0,
                after.drawn_length / 1000.0, r.ink.measured_ratio,
                bytes / static_cast<double>(after.vertices),
                bytes / static_cast<double>(after.segments), now() - t0);
    std::fflush(stdout);
  }
  std::filesystem::remove(tmp);
  return 0;
}
