// The tiled coverage rasteriser: tiles and region cuts change nothing but anti-aliasing noise,
// ink is conserved, buried regions come out solid, and hopeless drawings end in
// Error("raster", ...) before any drawing starts.
#include "scribble/raster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "scribble/error.hpp"
#include "scribble/evaluate.hpp"

namespace scribble {
namespace {

// A random walk, a closed polygon, long lines across and beyond the frame, a one-point line
// and dots: under 1000 pieces, so a frame-sized tile is a single Cairo call.
Drawing random_drawing(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Drawing d;
  d.width = w;
  d.height = h;
  d.line_width = 0.8;
  d.dot_diameter = 1.5;
  Polyline walk;
  Point p{w / 2.0, h / 2.0};
  for (int i = 0; i < 400; ++i) {
    walk.points.push_back(p);
    p = {std::clamp(p.x + 6.0 * (u(rng) - 0.5), 0.0, 1.0 * w),
         std::clamp(p.y + 6.0 * (u(rng) - 0.5), 0.0, 1.0 * h)};
  }
  d.lines.push_back(walk);
  Polyline polygon;
  polygon.closed = true;
  for (int i = 0; i < 7; ++i) polygon.points.push_back({u(rng) * w, u(rng) * h});
  d.lines.push_back(polygon);
  for (int i = 0; i < 60; ++i) {
    d.lines.push_back({{{-20.0, u(rng) * h}, {w + 20.0, u(rng) * h}}, false});
  }
  d.lines.push_back({{{w / 3.0, h / 3.0}}, false});
  for (int i = 0; i < 200; ++i) d.dots.push_back({u(rng) * w, u(rng) * h});
  return d;
}

double max_abs_difference(const Coverage& a, const Coverage& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.ink.size(); ++i) {
    m = std::max(m, std::abs(static_cast<double>(a.ink[i]) - b.ink[i]));
  }
  return m;
}

TEST(RasterTiles, TilingGivesTheCoverageOfOneRegion) {
  const Drawing d = random_drawing(96, 64, 7);
  RasterOptions one;
  one.tile = 1 << 20;  // the whole frame, everything in one Cairo path
  const Coverage ref = rasterize(d, one);
  for (int tile : {16, 20, 64, 100, 256}) {
    RasterOptions o;
    o.tile = tile;
    const Coverage c = rasterize(d, o);
    ASSERT_EQ(c.width, ref.width);
    ASSERT_EQ(c.height, ref.height);
    EXPECT_NEAR(c.total(), ref.total(), 2e-4 * ref.total()) << "tile " << tile;
    // Cairo's anti-aliasing depends a little on the rest of the path (up to 1/15 of a sample
    // at an edge), nothing else does.
    EXPECT_LT(max_abs_difference(c, ref), 0.03) << "tile " << tile;
  }
}

// Bands of tiles drawn on several threads give the same coverage as on one, sample for sample
// (each band's rows are its own), and the work budget still holds across them.
TEST(RasterTiles, ThreadsDoNotChangeTheCoverage) {
  const Drawing d = random_drawing(96, 64, 11);
  RasterOptions one;
  one.tile = 16;
  one.threads = 1;
  const Coverage ref = rasterize(d, one);
  for (int threads : {2, 3, 8}) {
    RasterOptions o = one;
    o.threads = threads;
    const Coverage c = rasterize(d, o);
    ASSERT_EQ(c.ink.size(), ref.ink.size());
    EXPECT_EQ(c.ink, ref.ink) << threads << " threads";
  }
  RasterOptions tight = one;
  tight.threads = 2;
  tight.max_work = 1.0;
  EXPECT_THROW(rasterize(d, tight), Error);
}

// 64 x 64 short disjoint strokes, far more than one Cairo call holds, so regions are cut,
// and a polyline across many small tiles: the ink does not depend on the cuts and is the
// strokes' area (less a little at the caps, which Cairo draws as polygons within 0.1 sample).
TEST(RasterTiles, CutRegionsAndTileSeamsConserveInk) {
  Drawing d;
  d.width = d.height = 128;
  d.line_width = 0.5;
  double expected = 0.0;
  for (int j = 0; j < 64; ++j) {
    for (int i = 0; i < 64; ++i) {
      const double a = 0.37 * (i + 64 * j), len = 1.2;
      const Point c{2.0 * i + 1.0, 2.0 * j + 1.0};
      const Point e{0.5 * len * std::cos(a), 0.5 * len * std::sin(a)};
      d.lines.push_back({{{c.x - e.x, c.y - e.y}, {c.x + e.x, c.y + e.y}}, false});
      expected += d.line_width * len + std::numbers::pi * d.line_width * d.line_width / 4.0;
    }
  }
  const double whole = rasterize(d).total();
  EXPECT_NEAR(whole, expected, 0.01 * expected);
  for (int tile : {1 << 20, 40, 16}) {
    RasterOptions o;
    o.tile = tile;
    EXPECT_NEAR(rasterize(d, o).total(), whole, 1e-4 * whole) << "tile " << tile;
  }
  Drawing wave;
  wave.width = wave.height = 128;
  wave.line_width = 0.4;
  Polyline line;
  for (int i = 0; i <= 2000; ++i) {
    const double x = 4.0 + 120.0 * i / 2000.0;
    line.points.push_back({x, 64.0 + 50.0 * std::sin(x / 7.0)});
  }
  wave.lines.push_back(line);
  const double ink = wave.line_width * total_length(wave) +
                     std::numbers::pi * wave.line_width * wave.line_width / 4.0;
  for (int tile : {1 << 20, 16}) {
    RasterOptions o;
    o.tile = tile;
    EXPECT_NEAR(rasterize(wave, o).total(), ink, 0.005 * ink) << "tile " << tile;
  }
}

// Long lines crossing one another over and over (the adversarial shape of issue 14).
Drawing zigzag(int w, int h, int lines, double width, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Drawing d;
  d.width = w;
  d.height = h;
  d.line_width = width;
  Polyline z;
  for (int i = 0; i <= lines; ++i) z.points.push_back({i % 2 ? w + 10.0 : -10.0, u(rng) * h});
  d.lines.push_back(z);
  return d;
}

// When a sample of the lines already buries a region in ink, the rest is skipped: the result
// is still the union, solid (the frame's edge, where lines turn, may keep slivers).
TEST(RasterTiles, BuriedRegionsComeOutSolid) {
  const Drawing d = zigzag(128, 128, 20000, 3.0, 3);
  const Coverage c = rasterize(d);
  for (int y = 2; y < 126; ++y) {
    for (int x = 2; x < 126; ++x) ASSERT_EQ(c.ink[y * 128 + x], 1.0f) << x << ", " << y;
  }
  EXPECT_GT(c.total(), 0.999 * 128 * 128);
}

TEST(RasterBudget, AHopelessDrawingFailsAtOnceWithAnError) {
  const Drawing d = zigzag(64, 64, 3000, 0.02, 5);
  RasterOptions o;
  o.max_work = 1e5;
  try {
    rasterize(d, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "raster");
    EXPECT_NE(e.reason().find("budget"), std::string::npos) << e.reason();
  }
  EvalOptions eo;
  eo.sigmas = {2.0};
  eo.raster_work = 1e5;
  const DensityMap target(64, 64, std::vector<double>(64 * 64, 0.1));
  EXPECT_THROW(evaluate(d, target, eo), Error);
  // The budget scales with the drawing: a few of the same lines fit in it.
  EXPECT_NO_THROW(rasterize(zigzag(64, 64, 10, 0.02, 5), o));
  eo.raster_work = -1.0;
  EXPECT_THROW(eo.validate(), Error);
}

TEST(Rasterize, GridSizeCoordinatesAndPensAreChecked) {
  Drawing d = random_drawing(40, 30, 1);
  RasterOptions o;
  o.width = 50;
  o.height = 20;
  const Coverage c = rasterize(d, o);
  EXPECT_EQ(c.width, 50);
  EXPECT_EQ(c.height, 20);
  EXPECT_GT(c.total(), 0.0);
  Drawing wide = d;
  wide.line_width = 1e9;
  EXPECT_THROW(rasterize(wide), Error);
  Drawing bad = d;
  bad.lines[0].points[3].x = std::nan("");
  EXPECT_THROW(rasterize(bad), Error);
  bad = d;
  bad.dots[0].y = INFINITY;
  EXPECT_THROW(rasterize(bad), Error);
}

}  // namespace
// A pen tap (a stroke that stays on its point) inks a disc of the pen's width, exactly as a dot
// of that diameter does.
TEST(Raster, PenTapsInkLikeDotsOfThePensWidth) {
  Drawing dots, taps;
  dots.width = taps.width = dots.height = taps.height = 200;
  for (int k = 0; k < 400; ++k) {  // a 20 x 20 grid 9.5 apart, off the pixel grid: no overlaps
    const Point p{5.0 + 9.5 * (k % 20) + 0.031 * k, 5.0 + 9.5 * (k / 20) + 0.017 * k};
    dots.dots.push_back(p);
    taps.lines.push_back(Polyline{{p, p}, false});
  }
  for (double d : {1.0, 1.7, 4.0}) {
    dots.dot_diameter = d;
    taps.line_width = d;
    const double a = rasterize(dots).total(), b = rasterize(taps).total();
    EXPECT_NEAR(b, a, 1e-6 * a) << d;
    EXPECT_NEAR(a, 400 * 0.25 * 3.14159265 * d * d, 0.02 * a) << d;  // discs
  }
}

}  // namespace scribble
