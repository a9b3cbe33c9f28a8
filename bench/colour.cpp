// Colour fidelity (issue 18): the colour photos in ../shared/images rendered with the cmyk
// pens and with today's single black pen, both measured by evaluate_colour (mean and 95th
// percentile CIE76 / CIEDE2000 of the blurred composite against the blurred photo at sigma =
// 1x and 2x the point spacing, L* error, each pen's ink ratio). Prints a table and writes a
// contact sheet per photo (photo, black pen, cmyk composite, each pen's layer). A second table
// measures the grey pipeline's tone space: the black pen with --tone-space pixel (the paper's
// rule, the default until 2026-12-18 and the colour table's baseline) and linear (the default
// now), its L* error and Delta E against the photo (camera too).
//   bench_colour [--quick] [-n N] [--calibrate K] [--pens SET] [--out DIR]
//     --quick  astronaut only, tsp only; -n defaults to 6000 (all pens together)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "scribble/error.hpp"
#include "scribble/evaluate_colour.hpp"
#include "scribble/pipeline.hpp"
#include "scribble/write.hpp"
#include "support/images.hpp"

namespace {

using namespace scribble;

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// sRGB bytes of a tile: the photo's colour, or a composite's reflectance.
std::vector<std::uint8_t> photo_tile(const Image& img) {
  std::vector<std::uint8_t> out(3 * img.grey.size());
  for (std::size_t i = 0; i < img.grey.size(); ++i) {
    const Rgb c = pixel_colour(img, i);
    out[3 * i] = static_cast<std::uint8_t>(std::lround(255.0 * c.r));
    out[3 * i + 1] = static_cast<std::uint8_t>(std::lround(255.0 * c.g));
    out[3 * i + 2] = static_cast<std::uint8_t>(std::lround(255.0 * c.b));
  }
  return out;
}

std::vector<std::uint8_t> composite_tile(const std::vector<InkLayer>& layers, int w, int h) {
  RasterOptions ro;
  ro.scale = w / layers.front().drawing.width;
  ro.width = w;
  ro.height = h;
  const ColourRaster c = composite(layers, ro);
  std::vector<std::uint8_t> out(c.rgb.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = static_cast<std::uint8_t>(std::lround(255.0 * linear_to_srgb(c.rgb[i])));
  }
  return out;
}

void write_sheet(const std::vector<std::vector<std::uint8_t>>& tiles, int tw, int th,
                 const std::string& path) {
  const int gap = 4, columns = static_cast<int>(tiles.size());
  const int w = columns * (tw + gap) + gap, h = th + 2 * gap;
  std::vector<std::uint8_t> sheet(3 * static_cast<std::size_t>(w) * h, 160);
  for (int k = 0; k < columns; ++k)
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x)
        for (int c = 0; c < 3; ++c)
          sheet[3 * (static_cast<std::size_t>(y + gap) * w + gap + k * (tw + gap) + x) + c] =
              tiles[k][3 * (static_cast<std::size_t>(y) * tw + x) + c];
  write_rgb_png(sheet, w, h, path);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int n = 6000, calibrate = 2;
  std::string out_dir = "out/colour", pen_set = "cmyk";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "-n") && i + 1 < argc)
      n = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--calibrate") && i + 1 < argc)
      calibrate = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--pens") && i + 1 < argc)
      pen_set = argv[++i];
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
      out_dir = argv[++i];
    else {
      std::fprintf(stderr,
                   "usage: bench_colour [--quick] [-n N] [--calibrate K] [--pens SET] "
                   "[--out DIR]\n");
      return 2;
    }
  }
  std::filesystem::create_directories(out_dir);
  std::vector<std::string> photos = {"astronaut.png", "coffee.png", "retina.jpg", "camera.png"};
  std::string tone_table =
      "| photo | style | pixel: L* MAE (h / 2h) | linear: L* MAE (h / 2h) | pixel: dE76 (2h) | "
      "linear: dE76 (2h) |\n| --- | --- | --- | --- | --- | --- |\n";
  std::vector<Style> styles = {Style::kTsp, Style::kVoronoi};
  if (quick) photos.resize(1), styles.resize(1);
  LoadOptions lo;
  lo.keep_colour = true;
  ColourOptions colour;
  colour.pens = parse_pens(pen_set);
  std::printf("bench_colour: %s pens, n = %d in total, --calibrate %d, sigma = 1x / 2x spacing\n",
              pen_set.c_str(), n, calibrate);
  std::printf(
      "| photo | style | black pen dE76 (h / 2h) | %s dE76 (h / 2h) | ratio (2h) | "
      "dE76 p95 (2h) | dE2000 mean / p95 (2h) | L* MAE (2h) black / colour | pen ink "
      "ratios | colour s |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n",
      pen_set.c_str());
  for (const std::string& name : photos) {
    Image photo;
    try {
      photo = load_image(bench::shared_image(name), lo);
    } catch (const Error& e) {
      std::printf("skipped %s: %s\n", name.c_str(), e.what());
      continue;
    }
    if (photo.width > 512) photo = bench::resized(photo, 512, 512 * photo.height / photo.width);
    for (Style style : styles) {
      RenderOptions ro;
      ro.stipple.count = n;
      ro.connect.style = style;
      ro.calibration.passes = calibrate;
      RenderOptions pixel_ro = ro;  // the black pen as the issue measured it
      pixel_ro.tone_space = ToneSpace::kPixel;
      const RenderResult black = render(photo, pixel_ro);
      const double t0 = now();
      const ColourRenderResult cr = render_colour(photo, colour, ro);
      const double seconds = now() - t0;  // the colour render's
      std::vector<InkLayer> layers;
      std::vector<double> targets;
      int total = 0;
      for (const PenRender& p : cr.pens) {
        if (!p.drawn) continue;
        layers.push_back({p.render.drawing, p.pen});
        targets.push_back(p.target_ink);
        total += p.render.count;
      }
      ColourEvalOptions eo;
      eo.point_count = n;
      const std::vector<InkLayer> mono = {{black.drawing, parse_pens("black")[0]}};
      const ColourReport b = evaluate_colour(mono, photo, {}, eo);
      RenderOptions lo_ro = ro;
      lo_ro.tone_space = ToneSpace::kLinear;
      const ColourReport bl =
          evaluate_colour({{render(photo, lo_ro).drawing, mono[0].pen}}, photo, {}, eo);
      char tone_row[256];
      std::snprintf(
          tone_row, sizeof tone_row, "| %s | %s | %.2f / %.2f | %.2f / %.2f | %.2f | %.2f |\n",
          name.c_str(), std::string(style_name(style)).c_str(), b.per_sigma[0].lightness_mae,
          b.per_sigma[1].lightness_mae, bl.per_sigma[0].lightness_mae,
          bl.per_sigma[1].lightness_mae, b.per_sigma[1].mean_de76, bl.per_sigma[1].mean_de76);
      tone_table += tone_row;
      const ColourReport c = evaluate_colour(layers, photo, targets, eo);
      std::string inks;
      for (std::size_t k = 0; k < layers.size(); ++k) {
        char s[64];
        std::snprintf(s, sizeof s, "%s%s %.3f", k ? ", " : "", layers[k].pen.name.c_str(),
                      c.ink_ratio[k]);
        inks += s;
      }
      std::printf(
          "| %s | %s | %.2f / %.2f | %.2f / %.2f | %.2f | %.2f | %.2f / %.2f | %.2f / %.2f "
          "| %s (%d points) | %.0f |\n",
          name.c_str(), std::string(style_name(style)).c_str(), b.per_sigma[0].mean_de76,
          b.per_sigma[1].mean_de76, c.per_sigma[0].mean_de76, c.per_sigma[1].mean_de76,
          c.per_sigma[1].mean_de76 / b.per_sigma[1].mean_de76, c.per_sigma[1].p95_de76,
          c.per_sigma[1].mean_de2000, c.per_sigma[1].p95_de2000, b.per_sigma[1].lightness_mae,
          c.per_sigma[1].lightness_mae, inks.c_str(), total, seconds);
      std::fflush(stdout);
      std::vector<std::vector<std::uint8_t>> tiles = {
          photo_tile(photo), composite_tile(mono, photo.width, photo.height),
          composite_tile(layers, photo.width, photo.height)};
      for (const InkLayer& l : layers)
        tiles.push_back(composite_tile({l}, photo.width, photo.height));
      const std::string stem = std::filesystem::path(name).stem().string();
      write_sheet(tiles, photo.width, photo.height,
                  out_dir + "/" + stem + "-" + std::string(style_name(style)) + ".png");
    }
  }
  std::printf("\nGrey pipeline, one black pen, by tone space (--calibrate %d):\n%s", calibrate,
              tone_table.c_str());
  return 0;
}
