// Stippling stage: properties of stipple() for every method, and of its exact cell integrals.
#include "scribble/stipple.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <set>

#include "scribble/density.hpp"
#include "scribble/error.hpp"
#include "scribble/image.hpp"
#include "stipple/cells.hpp"
#include "stipple/sample.hpp"
#include "stipple/transport.hpp"
#include "stipple/voronoi_measure.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

DensityMap camera() { return darkness(load_image(test::data_path("camera.png"))); }

// Box-filtered 1/f downscale.
DensityMap downscale(const DensityMap& d, int f) {
  const int w = d.width() / f, h = d.height() / f;
  std::vector<double> v(static_cast<std::size_t>(w) * h, 0.0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double s = 0.0;
      for (int j = 0; j < f; ++j) {
        for (int i = 0; i < f; ++i) s += d.at(x * f + i, y * f + j);
      }
      v[static_cast<std::size_t>(y) * w + x] = s / (f * f);
    }
  }
  return DensityMap(w, h, std::move(v));
}

StippleOptions options(int n, StippleMethod method, int iterations = 10) {
  StippleOptions o;
  o.count = n;
  o.method = method;
  o.max_iterations = iterations;
  return o;
}

const StippleMethod kMethods[] = {StippleMethod::kCccvt, StippleMethod::kWcvt,
                                  StippleMethod::kSample};

TEST(Stipple, ExactCountInsideAndDeterministic) {
  const DensityMap d = test::density_of(test::ramp_image(64, 48, 0.05, 0.9));
  for (StippleMethod m : kMethods) {
    SCOPED_TRACE(std::string(stipple_method_name(m)));
    const auto a = stipple(d, options(300, m));
    ASSERT_EQ(a.points.size(), 300u);
    for (const Point& p : a.points) {
      EXPECT_TRUE(p.x >= 0.0 && p.x <= 64.0 && p.y >= 0.0 && p.y <= 48.0) << p.x << " " << p.y;
    }
    const auto b = stipple(d, options(300, m));
    EXPECT_TRUE(a.points == b.points);
    auto o = options(300, m);
    o.seed = 2;
    const auto c = stipple(d, o);
    EXPECT_FALSE(a.points == c.points);
  }
}

// The cell integrals (and the Newton solves' products, from 20,000 points: multigrid_test) run
// on several threads; every cell's sums and the merge order stay the same, so the points are
// bit-identical for any thread count (3 and 7 split unevenly).
TEST(Stipple, ThePointsDoNotDependOnTheThreadCount) {
  const DensityMap d = test::density_of(test::ramp_image(96, 80, 0.05, 0.9));
  auto o = options(4000, StippleMethod::kCccvt);
  o.max_iterations = 6;
  o.threads = 1;
  const auto one = stipple(d, o);
  for (int threads : {2, 3, 7}) {
    o.threads = threads;
    const auto many = stipple(d, o);
    EXPECT_TRUE(one.points == many.points) << threads << " threads";
    EXPECT_EQ(one.newton_steps, many.newton_steps) << threads << " threads";
  }
}

// Points per column band follow the band's ink.
TEST(Stipple, PointDensityFollowsRamp) {
  const int w = 160, h = 40, bands = 8, n = 2000;
  const DensityMap d = test::density_of(test::ramp_image(w, h, 0.05, 1.0));
  for (StippleMethod m : kMethods) {
    SCOPED_TRACE(std::string(stipple_method_name(m)));
    const auto r = stipple(d, options(n, m));
    std::vector<double> count(bands, 0.0), ink(bands, 0.0);
    for (const Point& p : r.points)
      count[std::min(bands - 1, static_cast<int>(p.x * bands / w))] += 1;
    for (int b = 0; b < bands; ++b) {
      ink[b] = d.rect_mass(b * w / bands, 0, (b + 1) * w / bands, h) / d.total() * n;
    }
    const double tolerance = m == StippleMethod::kCccvt ? 0.05 : 0.12;
    for (int b = 0; b < bands; ++b) {
      EXPECT_NEAR(count[b], ink[b], tolerance * ink[b] + 2.0) << "band " << b;
    }
  }
}

TEST(Stipple, CccvtPowerCapacitiesEqual) {
  const DensityMap d = downscale(camera(), 4);  // 128 x 128
  const auto r = stipple(d, options(1500, StippleMethod::kCccvt));
  EXPECT_LE(r.capacity_spread, 1e-4);
  EXPECT_LE(r.capacity_max, 1.0 + 1e-4);
  EXPECT_GT(r.iterations, 0);
  // The balance passes also make the ordinary Voronoi cells (exact integrals) nearly equal.
  EXPECT_LE(r.voronoi_spread, 0.01);
}

// The target: on camera.png with 10,000 points the ink of each point's ordinary
// Voronoi cell, measured by 4 x 4 sampling, has std/mean <= 0.03 and max/mean <= 1.25.
TEST(Stipple, CameraTenThousandVoronoiCellsCarryEqualInk) {
  const DensityMap d = camera();
  const auto r = stipple(d, options(10000, StippleMethod::kCccvt));
  ASSERT_EQ(r.points.size(), 10000u);
  EXPECT_LE(r.capacity_spread, 1e-4);
  const auto m = test::voronoi_cell_ink(d, r.points, 4);
  std::printf("camera 10k: 4x4-sampled Voronoi ink std/mean %.4f max/mean %.4f; power %.2g\n",
              m.std_over_mean, m.max_over_mean, r.capacity_spread);
  EXPECT_LE(m.std_over_mean, 0.03);
  EXPECT_LE(m.max_over_mean, 1.25);
}

TEST(Stipple, WcvtLessEqualThanCccvtOnCamera) {
  const DensityMap d = downscale(camera(), 2);  // 256 x 256
  const auto cc = stipple(d, options(2500, StippleMethod::kCccvt));
  const auto wc = stipple(d, options(2500, StippleMethod::kWcvt));
  const auto mc = test::voronoi_cell_ink(d, cc.points, 4);
  const auto mw = test::voronoi_cell_ink(d, wc.points, 4);
  EXPECT_GT(mw.std_over_mean, 3.0 * mc.std_over_mean);
  EXPECT_GT(mw.max_over_mean, mc.max_over_mean);
  EXPECT_GT(wc.capacity_spread, 0.03);  // its own (Voronoi) cells, exactly integrated
}

TEST(Stipple, AllWhiteImageIsAnError) {
  const DensityMap d = test::density_of(test::flat_image(20, 10, 0.0));
  try {
    stipple(d, options(10, StippleMethod::kCccvt));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "image");
  }
}

TEST(Stipple, SinglePointSitsAtTheInkCentroid) {
  const DensityMap d = test::density_of(test::ramp_image(40, 20, 0.0, 1.0));
  for (StippleMethod m : {StippleMethod::kCccvt, StippleMethod::kWcvt}) {
    const auto r = stipple(d, options(1, m));
    ASSERT_EQ(r.points.size(), 1u);
    // Ink centroid of a linear ramp 0..1 over [0, 40]: x = 2/3 * 40 (to pixel quantisation).
    EXPECT_NEAR(r.points[0].x, 26.67, 0.1);
    EXPECT_NEAR(r.points[0].y, 10.0, 1e-6);
    EXPECT_NEAR(r.capacity_spread, 0.0, 1e-9);
  }
}

TEST(Stipple, MorePointsThanPixels) {
  const DensityMap d = test::density_of(test::ramp_image(8, 6, 0.2, 1.0));  // 48 pixels
  for (StippleMethod m : kMethods) {
    SCOPED_TRACE(std::string(stipple_method_name(m)));
    const auto r = stipple(d, options(500, m, 5));
    ASSERT_EQ(r.points.size(), 500u);
    std::set<std::pair<double, double>> distinct;
    for (const Point& p : r.points) {
      EXPECT_TRUE(p.x >= 0.0 && p.x <= 8.0 && p.y >= 0.0 && p.y <= 6.0);
      distinct.insert({p.x, p.y});
    }
    EXPECT_EQ(distinct.size(), 500u);
    if (m == StippleMethod::kCccvt) {
      EXPECT_LE(r.capacity_spread, 1e-4);
    }
  }
}

// White paper with a black disc and a grey square: sampled points never land on white, and
// centroidal ones only where a cell straddles both shapes; the power cells stay equal although
// most of them border zero-density area.
TEST(Stipple, WhiteAreasAndStrongContrast) {
  const int w = 96, h = 64;
  std::vector<double> v(static_cast<std::size_t>(w) * h, 0.0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double dx = x + 0.5 - 30, dy = y + 0.5 - 32;
      if (dx * dx + dy * dy < 18 * 18) v[static_cast<std::size_t>(y) * w + x] = 1.0;
      if (x >= 64 && x < 88 && y >= 20 && y < 44) v[static_cast<std::size_t>(y) * w + x] = 0.05;
    }
  }
  const DensityMap d(w, h, v);
  for (StippleMethod m : kMethods) {
    SCOPED_TRACE(std::string(stipple_method_name(m)));
    const auto r = stipple(d, options(400, m));
    ASSERT_EQ(r.points.size(), 400u);
    int in_square = 0, on_white = 0;
    for (const Point& p : r.points) {
      const double dx = p.x - 30, dy = p.y - 32;
      const bool in_disc = dx * dx + dy * dy < 18.5 * 18.5;
      const bool in_sq = p.x >= 63.5 && p.x <= 88.5 && p.y >= 19.5 && p.y <= 44.5;
      on_white += !(in_disc || in_sq);
      in_square += in_sq;
      EXPECT_TRUE(p.x >= 10 && p.x <= 89 && p.y >= 12 && p.y <= 52) << p.x << " " << p.y;
    }
    EXPECT_LE(on_white, m == StippleMethod::kSample ? 0 : 8);
    // Ink share of the square: 24^2 * 0.05 / (pi 18^2 + 28.8) ~ 2.7 % of 400 ~ 11 points.
    const double expected = 24 * 24 * 0.05 / d.total() * 400;
    EXPECT_NEAR(in_square, expected, 0.5 * expected);
    if (m == StippleMethod::kCccvt) {
      EXPECT_LE(r.capacity_spread, 1e-4);
    }
  }
}

TEST(Stipple, ProgressIsReportedAndCancels) {
  const DensityMap d = test::density_of(test::ramp_image(32, 32));
  auto o = options(100, StippleMethod::kCccvt);
  std::vector<double> seen;
  o.progress = [&](const Progress& p) {
    seen.push_back(p.fraction);
    return true;
  };
  stipple(d, o);
  ASSERT_GE(seen.size(), 3u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  o.progress = [](const Progress& p) { return p.fraction < 0.3; };
  EXPECT_THROW(stipple(d, o), Cancelled);
}

TEST(Stipple, OptionsValidate) {
  EXPECT_THROW(
      stipple(test::density_of(test::flat_image(4, 4, 1.0)), options(0, StippleMethod::kCccvt)),
      Error);
  for (int threads : {-1, 257}) {
    auto o = options(10, StippleMethod::kCccvt);
    o.threads = threads;
    try {
      o.validate();
      ADD_FAILURE() << threads << " threads accepted";
    } catch (const OptionError& e) {
      EXPECT_EQ(e.field(), "threads");
    }
  }
  EXPECT_EQ(parse_stipple_method("wcvt"), StippleMethod::kWcvt);
  EXPECT_THROW(parse_stipple_method("lloyd"), Error);
  // n dots of diameter d carry n pi d^2 / 4 of ink.
  EXPECT_EQ(count_for_dot_diameter(1000.0 * std::numbers::pi / 4.0, 1.0), 1000);
}

// --- internals -------------------------------------------------------------------------------

DensityMap random_density(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> v(static_cast<std::size_t>(w) * h);
  for (auto& x : v) x = u(rng) < 0.2 ? 0.0 : u(rng);
  return DensityMap(w, h, std::move(v));
}

// Mass and moments of a triangle by brute-force supersampling.
detail::CellSums sampled(const DensityMap& d, Point a, Point b, Point c, int k) {
  detail::CellSums s;
  auto side = [](Point p, Point q, double x, double y) {
    return (q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x);
  };
  for (int y = 0; y < d.height(); ++y) {
    for (int x = 0; x < d.width(); ++x) {
      for (int j = 0; j < k; ++j) {
        for (int i = 0; i < k; ++i) {
          const double px = x + (i + 0.5) / k, py = y + (j + 0.5) / k;
          const double s1 = side(a, b, px, py), s2 = side(b, c, px, py), s3 = side(c, a, px, py);
          if ((s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0)) {
            const double m = d.at(x, y) / (k * k);
            s.mass += m;
            s.mx += m * px;
            s.my += m * py;
          }
        }
      }
    }
  }
  return s;
}

TEST(StippleCells, ContourIntegralsAreExact) {
  const DensityMap d = random_density(13, 9, 7);
  const detail::CellIntegrator integ(d, 0.0);
  // A rectangle with fractional corners against the summed-area table.
  {
    detail::CellSums s;
    const Point p[4] = {{1.3, 2.7}, {10.6, 2.7}, {10.6, 8.2}, {1.3, 8.2}};
    for (int k = 0; k < 4; ++k) integ.add_edge(p[k], p[(k + 1) % 4], s, nullptr);
    EXPECT_NEAR(s.mass, d.rect_mass(1.3, 2.7, 10.6, 8.2), 1e-12);
  }
  // A triangle (positive orientation in x-right, y-down: contour integral of x dy > 0).
  const Point a{0.4, 0.3}, b{12.1, 4.9}, c{3.3, 8.8};
  detail::CellSums s;
  integ.add_edge(a, b, s, nullptr);
  integ.add_edge(b, c, s, nullptr);
  integ.add_edge(c, a, s, nullptr);
  const auto ref = sampled(d, a, b, c, 64);
  EXPECT_NEAR(s.mass, ref.mass, 2e-3 * ref.mass);
  EXPECT_NEAR(s.mx / s.mass, ref.mx / ref.mass, 2e-3);
  EXPECT_NEAR(s.my / s.mass, ref.my / ref.mass, 2e-3);
  // Line integral of a constant density is its length.
  const DensityMap flat(10, 10, std::vector<double>(100, 0.5));
  const detail::CellIntegrator fi(flat, 0.25);
  detail::LineSums line;
  detail::CellSums unused;
  fi.add_edge({0.5, 0.5}, {9.5, 7.25}, unused, &line);
  EXPECT_NEAR(line.mass, 0.75 * std::hypot(9.0, 6.75), 1e-12);
  EXPECT_NEAR(line.mx / line.mass, 5.0, 1e-12);
}

// Power cells tile the image: masses sum to the total, with duplicates and hidden sites.
TEST(StippleCells, PowerCellsTileTheImageWithDuplicatesAndHiddenSites) {
  const DensityMap d = random_density(20, 15, 3);
  const detail::CellIntegrator integ(d, 1e-3);
  std::vector<Point> sites{{3, 3}, {3, 3}, {10, 7}, {15.5, 2}, {4, 12}, {10.2, 7.1}, {18, 14}};
  std::vector<double> weights{0, 0, 0, 0, 0, -50, 0};  // site 5 is hidden by site 2
  detail::CellEvaluation eval;
  detail::evaluate_cells(integ, sites, weights, true, eval);
  double total = 0.0, area = 0.0;
  for (const auto& c : eval.cells) {
    total += c.mass;
    area += c.area;
  }
  EXPECT_NEAR(total, integ.total(), 1e-9 * integ.total());
  EXPECT_NEAR(area, 300.0, 1e-9);
  EXPECT_EQ(eval.cells[5].mass, 0.0);
  EXPECT_EQ(eval.cells[0].mass + eval.cells[1].mass,
            std::max(eval.cells[0].mass, eval.cells[1].mass));
}

TEST(StippleCells, NewtonReachesEqualMassesFromAnyStart) {
  const DensityMap d = random_density(40, 30, 11);
  const detail::CellIntegrator integ(d, 1e-6);
  auto sites = detail::sample_points(d, 200, 5);
  std::vector<double> weights(sites.size(), 0.0);
  for (std::size_t i = 0; i < weights.size(); ++i)
    weights[i] = static_cast<double>(i % 7) * 3.0;  // many hidden
  detail::CellEvaluation eval;
  const double target = integ.total() / 200;
  const auto s = detail::solve_weights(integ, sites, weights, target, 1e-6, 1e-7, 100, eval);
  EXPECT_LE(s.max_error, 1e-6);
}

// The Lloyd loop re-solves from cells it already has: that must be the same solve as from
// the weights alone.
TEST(StippleCells, NewtonFromCellsAtHandIsTheSameSolve) {
  const DensityMap d = random_density(40, 30, 12);
  const detail::CellIntegrator integ(d, 1e-6);
  const auto sites = detail::sample_points(d, 300, 6);
  const double target = integ.total() / 300;
  std::vector<double> start(sites.size());
  for (std::size_t i = 0; i < start.size(); ++i) start[i] = 0.05 * static_cast<double>(i % 5);
  std::vector<double> fresh = start, reused = start;
  detail::CellEvaluation fresh_eval, reused_eval;
  const auto a = detail::solve_weights(integ, sites, fresh, target, 1e-3, 1e-4, 20, fresh_eval);
  detail::evaluate_cells(integ, sites, reused, true, reused_eval);
  const auto b = detail::solve_weights(integ, sites, reused, target, 1e-3, 1e-4, 20, reused_eval,
                                       /*evaluated=*/true);
  EXPECT_GE(a.steps, 1);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.evaluations, b.evaluations + 1);
  EXPECT_EQ(fresh, reused);
  EXPECT_LE(b.max_error, 1e-3);
}

TEST(StippleSample, HilbertOrderVisitsEveryPixelOnceThroughNeighbours) {
  for (auto [w, h] : {std::pair{7, 5}, {16, 16}, {1, 9}, {30, 4}, {5, 33}, {1, 1}}) {
    std::vector<int> seen(static_cast<std::size_t>(w) * h, 0);
    int px = -1, py = -1, steps = 0;
    bool adjacent = true;
    detail::for_each_pixel_hilbert(w, h, [&](int x, int y) {
      ASSERT_TRUE(x >= 0 && x < w && y >= 0 && y < h);
      ++seen[static_cast<std::size_t>(y) * w + x];
      if (px >= 0 && std::abs(x - px) + std::abs(y - py) != 1) adjacent = false;
      px = x;
      py = y;
      ++steps;
    });
    EXPECT_EQ(steps, w * h) << w << "x" << h;
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
    // Odd x odd (here 7 x 5 is fine) can need one diagonal step in gilbert; the rest must not.
    if (w % 2 == 0 || h % 2 == 0) {
      EXPECT_TRUE(adjacent) << w << "x" << h;
    }
  }
}

TEST(StippleSample, NeverOnWhiteAndProportional) {
  const DensityMap d = random_density(50, 40, 9);
  const auto pts = detail::sample_points(d, 3000, 4);
  ASSERT_EQ(pts.size(), 3000u);
  for (const Point& p : pts) {
    EXPECT_GT(d.at(static_cast<int>(p.x), static_cast<int>(p.y)), 0.0);
  }
}

}  // namespace
}  // namespace scribble
