// render_colour(): the count shared by ink, equal ink per pen, each pen's count solved for its
// width, determinism, and a colour image drawn closer to its colours than one black pen.
#include <gtest/gtest.h>

#include <cmath>

#include "scribble/error.hpp"
#include "scribble/evaluate_colour.hpp"
#include "scribble/pipeline.hpp"

namespace scribble {
namespace {

// 96 x 96: hue across, light (top) to saturated (bottom).
Image colour_field(int w = 96, int h = 96) {
  Image img;
  img.width = w;
  img.height = h;
  img.grey.resize(static_cast<std::size_t>(w) * h);
  img.rgb.resize(3 * img.grey.size());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double t = x / (w - 1.0), s = y / (h - 1.0);
      const double r = 1.0 - s * (0.9 * t), g = 1.0 - s * 0.6 * std::abs(1.0 - 2.0 * t),
                   b = 1.0 - s * 0.9 * (1.0 - t);
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      img.rgb[3 * i] = static_cast<float>(r);
      img.rgb[3 * i + 1] = static_cast<float>(g);
      img.rgb[3 * i + 2] = static_cast<float>(b);
      img.grey[i] = static_cast<float>(0.299 * r + 0.587 * g + 0.114 * b);
    }
  }
  return img;
}

RenderOptions small(Style style, int n) {
  RenderOptions o;
  o.stipple.count = n;
  o.connect.style = style;
  o.calibration.passes = 1;
  return o;
}

TEST(RenderColour, CountIsSharedByInkAndEveryPenCarriesItsInk) {
  ColourOptions colour;
  colour.pens = parse_pens("cmyk");
  const ColourRenderResult r = render_colour(colour_field(), colour, small(Style::kTsp, 800));
  ASSERT_EQ(r.pens.size(), 4u);
  double ink = 0.0;
  int drawn_points = 0;
  for (const PenRender& p : r.pens) ink += p.target_ink;
  for (const PenRender& p : r.pens) {
    SCOPED_TRACE(p.pen.name);
    if (!p.drawn) continue;
    drawn_points += p.render.count;
    EXPECT_NEAR(p.render.count, 800 * p.target_ink / ink, 1.0);
    EXPECT_NEAR(p.render.ink.measured_ratio, 1.0, 0.02);
    EXPECT_NEAR(p.render.image_ink, p.target_ink, 1e-6 * p.target_ink);
  }
  EXPECT_NEAR(drawn_points, 800, 4);
}

TEST(RenderColour, APenWidthSolvesEachPensCountForItsOwnInk) {
  ColourOptions colour;
  colour.pens = parse_pens("cyan,magenta");
  colour.pens[1].width_mm = 3.0;  // the pen file's width wins over the render's
  RenderOptions o = small(Style::kTsp, 300);
  o.plot.width_mm = 96.0;  // 1 mm per pixel
  o.plot.pen_width_mm = 1.5;
  const ColourRenderResult r = render_colour(colour_field(), colour, o);
  ASSERT_TRUE(r.pens[0].drawn && r.pens[1].drawn);
  EXPECT_NEAR(r.pens[0].render.ink.width, 1.5, 1e-9);
  EXPECT_NEAR(r.pens[1].render.ink.width, 3.0, 1e-9);
  for (const PenRender& p : r.pens) EXPECT_NEAR(p.render.ink.measured_ratio, 1.0, 0.05);
}

TEST(RenderColour, NetsStayOffWhereTheirPenHasNoInk) {
  // Red left, blue right: yellow draws only the red, so its net must not cross the blue half.
  Image img = colour_field(96, 64);
  for (std::size_t i = 0; i < img.grey.size(); ++i) {
    const bool left = static_cast<int>(i % 96) < 48;
    img.rgb[3 * i] = left ? 0.85f : 0.15f;
    img.rgb[3 * i + 1] = 0.15f;
    img.rgb[3 * i + 2] = left ? 0.15f : 0.85f;
  }
  ColourOptions colour;
  colour.pens = parse_pens("cyan,magenta,yellow");
  const ColourRenderResult r = render_colour(img, colour, small(Style::kVoronoi, 900));
  const PenRender& yellow = r.pens[2];
  ASSERT_TRUE(yellow.drawn);
  double inside = 0.0, beyond = 0.0;
  for (const Polyline& l : yellow.render.drawing.lines) {
    for (std::size_t i = 0; i + 1 < l.points.size(); ++i) {
      const Point& a = l.points[i];
      const Point& b = l.points[i + 1];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      ((a.x + b.x) / 2.0 > 60.0 ? beyond : inside) += len;
    }
  }
  EXPECT_LT(beyond, 0.02 * inside);
  EXPECT_NEAR(yellow.render.ink.measured_ratio, 1.0, 0.02);
}

TEST(RenderColour, SameSeedSameLayers) {
  ColourOptions colour;
  colour.pens = parse_pens("cmy");
  const RenderOptions o = small(Style::kStipples, 300);
  const ColourRenderResult a = render_colour(colour_field(48, 48), colour, o);
  const ColourRenderResult b = render_colour(colour_field(48, 48), colour, o);
  for (std::size_t k = 0; k < a.pens.size(); ++k) {
    ASSERT_EQ(a.pens[k].render.drawing.dots.size(), b.pens[k].render.drawing.dots.size());
    for (std::size_t i = 0; i < a.pens[k].render.drawing.dots.size(); ++i) {
      EXPECT_EQ(a.pens[k].render.drawing.dots[i].x, b.pens[k].render.drawing.dots[i].x);
    }
  }
}

TEST(RenderColour, ColourPensDrawAColourImageCloserThanOneBlackPen) {
  const Image img = colour_field();
  for (Style style : {Style::kTsp, Style::kVoronoi}) {
    SCOPED_TRACE(style_name(style));
    const RenderOptions o = small(style, 1200);
    ColourOptions colour;
    colour.pens = parse_pens("cmyk");
    const ColourRenderResult c = render_colour(img, colour, o);
    std::vector<InkLayer> layers;
    for (const PenRender& p : c.pens)
      if (p.drawn) layers.push_back({p.render.drawing, p.pen});
    const RenderResult black = render(img, o);
    ColourEvalOptions eo;
    eo.point_count = 1200;
    const ColourReport rc = evaluate_colour(layers, img, {}, eo);
    const ColourReport rb = evaluate_colour({{black.drawing, parse_pens("black")[0]}}, img, {}, eo);
    EXPECT_LT(rc.per_sigma[1].mean_de76, 0.6 * rb.per_sigma[1].mean_de76);
    // Measured 2026-12-18: tsp ~6, voronoi ~13 (its sparse pens' long cell edges cross the
    // regions they should not ink); the photos' figures are bench_colour's (docs/colour.md).
    EXPECT_LT(rc.per_sigma[1].mean_de76, style == Style::kTsp ? 10.0 : 16.0);
    EXPECT_LE(rc.per_sigma[1].mean_de2000, rc.per_sigma[1].mean_de76);
    EXPECT_GE(rc.per_sigma[1].p95_de76, rc.per_sigma[1].mean_de76 * 0.9);
  }
}

TEST(RenderColour, RefusesNoPensAndAWhiteImage) {
  ColourOptions none;
  EXPECT_THROW(render_colour(colour_field(16, 16), none, small(Style::kTsp, 100)), OptionError);
  Image white = colour_field(16, 16);
  std::fill(white.rgb.begin(), white.rgb.end(), 1.0f);
  ColourOptions colour;
  colour.pens = parse_pens("cmyk");
  EXPECT_THROW(render_colour(white, colour, small(Style::kTsp, 100)), Error);
}

}  // namespace
}  // namespace scribble
