// The paper's comparison reproduced: every style, with and without the pre-processing, at
// equal ink, on a ramp chart and the photos in ../shared/images. Prints a table (tone
// exponent gamma, MAE at sigma = 1x and 2x the point spacing, ink ratio) and writes a contact
// sheet and a tone-curve plot (PNG) of the first image.
//   bench_tone [--quick] [-n N] [--calibrate K] [--out DIR]
//     --quick      ramp and camera only; DIR defaults to out/tone
//     --calibrate  also render each style with K calibration passes (line styles pre-processed,
//                  stipples not)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "scribble/chart.hpp"
#include "scribble/evaluate.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/raster.hpp"
#include "scribble/write.hpp"

namespace {

using namespace scribble;

struct Input {
  std::string name;
  Image image;
};

struct Row {
  std::string input, style;
  bool pre;
  int calibrate;
  double gamma, mae1, mae2, ink, seconds;
  std::vector<ToneBin> curve;
  Coverage coverage;
};

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Box-downscales a coverage raster by an integer factor.
Coverage downscale(const Coverage& c, int f) {
  Coverage out;
  out.width = c.width / f, out.height = c.height / f;
  out.ink.assign(static_cast<std::size_t>(out.width) * out.height, 0.0f);
  for (int y = 0; y < out.height * f; ++y)
    for (int x = 0; x < out.width * f; ++x)
      out.ink[static_cast<std::size_t>(y / f) * out.width + x / f] +=
          c.ink[static_cast<std::size_t>(y) * c.width + x] / static_cast<float>(f * f);
  return out;
}

void write_sheet(const std::vector<Coverage>& tiles, int columns, const std::string& path) {
  const int tw = tiles[0].width, th = tiles[0].height, gap = 4;
  const int rows = static_cast<int>((tiles.size() + columns - 1) / columns);
  const int w = columns * (tw + gap) + gap, h = rows * (th + gap) + gap;
  std::vector<std::uint8_t> grey(static_cast<std::size_t>(w) * h, 200);
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const int ox = gap + static_cast<int>(k % columns) * (tw + gap);
    const int oy = gap + static_cast<int>(k / columns) * (th + gap);
    for (int y = 0; y < th && y < tiles[k].height; ++y)
      for (int x = 0; x < tw && x < tiles[k].width; ++x)
        grey[static_cast<std::size_t>(oy + y) * w + ox + x] = static_cast<std::uint8_t>(std::lround(
            255.0 *
            (1.0 - std::clamp(tiles[k].ink[static_cast<std::size_t>(y) * tiles[k].width + x], 0.0f,
                              1.0f))));
  }
  write_grey_png(grey, w, h, path);
}

// Small multiples: one panel per style (in the table's order), the diagonal (dashed), the tone
// curve without pre-processing (dots) and with it (line). Drawn as a scribble Drawing.
void write_curves(const std::vector<Row>& rows, const std::string& input, const std::string& path) {
  std::vector<const Row*> pre, raw;
  for (const Row& r : rows)
    if (r.input == input && r.calibrate == 0) (r.pre ? pre : raw).push_back(&r);
  const int columns = 4, panel = 120, gap = 20;
  const int n = static_cast<int>(pre.size());
  Drawing d;
  d.width = columns * (panel + gap) + gap;
  d.height = ((n + columns - 1) / columns) * (panel + gap) + gap;
  d.line_width = 1.5;
  d.dot_diameter = 2.5;
  for (int k = 0; k < n; ++k) {
    const double ox = gap + (k % columns) * (panel + gap), oy = gap + (k / columns) * (panel + gap);
    auto at = [&](double t, double r) { return Point{ox + t * panel, oy + (1.0 - r) * panel}; };
    d.lines.push_back({{at(0, 0), at(1, 0), at(1, 1), at(0, 1)}, true});
    for (int i = 0; i < 10; ++i) {  // the diagonal, dashed
      d.lines.push_back({{at(i / 10.0, i / 10.0), at(i / 10.0 + 0.04, i / 10.0 + 0.04)}, false});
    }
    for (const Row* r : {pre[k], k < static_cast<int>(raw.size()) ? raw[k] : nullptr}) {
      if (!r) continue;
      Polyline curve;
      for (const ToneBin& b : r->curve)
        if (b.count > 0) curve.points.push_back(at(b.target_mean, b.rendered_mean));
      if (r->pre) {
        if (curve.points.size() >= 2) d.lines.push_back(curve);
      } else {
        for (const Point& p : curve.points) d.dots.push_back(p);
      }
    }
  }
  WriteOptions wo;
  wo.png_scale = 2.0;
  write_drawing(d, path, Format::kPng, wo);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int n = 5000, calibrate = 0;
  std::string out_dir = "out/tone";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "-n") && i + 1 < argc)
      n = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
      out_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--calibrate") && i + 1 < argc)
      calibrate = std::atoi(argv[++i]);
  }
  std::filesystem::create_directories(out_dir);
  std::vector<Input> inputs;
  inputs.push_back({"ramp", make_chart(ChartKind::kRamp, 512, 256)});
  for (const char* name : {"camera", "astronaut", "coffee"}) {
    if (quick && std::strcmp(name, "camera") != 0) continue;
    inputs.push_back(
        {name, load_image(std::string(SCRIBBLE_SHARED_DIR) + "/images/" + name + ".png")});
  }
  std::vector<Row> rows;
  std::printf("tone comparison, n = %d points (rectangles for rd-*), equal ink, sigma = h and 2h\n",
              n);
  std::printf("%-10s %-10s %-4s %7s %8s %8s %7s %7s\n", "input", "style", "pre", "gamma", "MAE(h)",
              "MAE(2h)", "ink", "sec");
  for (const Input& in : inputs) {
    const DensityMap target = darkness(in.image);
    for (const StyleInfo& info : styles()) {
      const Style s = info.style;
      for (int variant = 0; variant < (calibrate > 0 ? 3 : 2); ++variant) {
        // Stipples are calibrated as they are meant to be drawn: without pre-processing.
        const bool pre = variant == 1 || (variant == 2 && info.preprocess);
        RenderOptions ro;
        ro.connect.style = s;
        ro.stipple.count = n;
        ro.preprocess = pre;
        ro.calibration.passes = variant == 2 ? calibrate : 0;
        ro.connect.tour.time_limit = 1.0;
        const double t0 = now();
        const RenderResult r = render(in.image, ro);
        const double secs = now() - t0;
        EvalOptions eo;
        eo.point_count = n;
        const ToneReport t = evaluate(r.drawing, target, eo);
        Row row{in.name,
                std::string(style_name(s)),
                pre,
                ro.calibration.passes,
                t.per_sigma[0].gamma,
                t.per_sigma[0].mae,
                t.per_sigma[1].mae,
                t.ink_ratio,
                secs,
                t.per_sigma[0].curve,
                {}};
        if (&in == &inputs[1] || (quick && &in == &inputs.back())) {
          row.coverage =
              downscale(rasterize_on_grid(r.drawing, in.image.width, in.image.height), 2);
        }
        const std::string label = variant == 2 ? "cal" + std::to_string(calibrate)
                                  : pre        ? "yes"
                                               : "no";
        std::printf("%-10s %-10s %-4s %7.3f %8.4f %8.4f %7.3f %7.1f\n", in.name.c_str(),
                    row.style.c_str(), label.c_str(), row.gamma, row.mae1, row.mae2, row.ink, secs);
        std::fflush(stdout);
        rows.push_back(std::move(row));
      }
    }
  }
  // Contact sheet of the first photo: the original then each style without pre-processing
  // (top row); the pre-processed image then each style with it (middle row); with
  // --calibrate, the original then each style calibrated (bottom row).
  const Input& photo = inputs[1];
  std::vector<Coverage> tiles;
  Coverage orig{photo.image.width, photo.image.height, {}};
  for (float g : photo.image.grey) orig.ink.push_back(1.0f - g);
  const DensityMap pre = preprocess(darkness(photo.image), PreprocessOptions{});
  Coverage pc{photo.image.width, photo.image.height, {}};
  for (double v : pre.values()) pc.ink.push_back(static_cast<float>(v));
  for (bool p : {false, true}) {
    tiles.push_back(downscale(p ? pc : orig, 2));
    for (const Row& r : rows)
      if (r.input == photo.name && r.pre == p && r.calibrate == 0) tiles.push_back(r.coverage);
  }
  if (calibrate > 0) {  // third row: the original, then each style calibrated
    tiles.push_back(downscale(orig, 2));
    for (const Row& r : rows)
      if (r.input == photo.name && r.calibrate > 0) tiles.push_back(r.coverage);
  }
  write_sheet(tiles, 13, out_dir + "/contact-" + photo.name + ".png");
  write_curves(rows, photo.name, out_dir + "/curves-" + photo.name + ".png");
  write_curves(rows, "ramp", out_dir + "/curves-ramp.png");
  std::printf("wrote %s/contact-%s.png, curves-%s.png, curves-ramp.png\n", out_dir.c_str(),
              photo.name.c_str(), photo.name.c_str());
  return 0;
}
