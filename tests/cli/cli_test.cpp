// CLI smoke tests: the error conventions (one line "scribble: <what>: <why>", exit 2, no
// output file left behind) and the main commands end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "cli/run.hpp"
#include "scribble/image.hpp"
#include "scribble/style.hpp"
#include "scribble/svg_read.hpp"
#include "support/synthetic.hpp"

namespace {

namespace fs = std::filesystem;

using scribble::test::Result;
using scribble::test::slurp_file;

Result scribble(const std::string& args, const std::string& dir) {
  return scribble::test::run_scribble(args, dir);
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = scribble::test::temp_dir(); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  // Only the capture files may be in the directory besides `allowed`.
  void expect_no_leftovers(const std::set<std::string>& allowed = {}) const {
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      if (name == "stdout.txt" || name == "stderr.txt" || allowed.count(name)) continue;
      ADD_FAILURE() << "left behind: " << name;
    }
  }
  void expect_error(const Result& r, const std::string& needle) const {
    scribble::test::expect_one_line_error(r, needle);
  }
  std::string dir_;
};

TEST_F(CliTest, VersionAndHelp) {
  Result v = scribble("--version", dir_);
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.out.find("scribble "), std::string::npos);
  Result h = scribble("preprocess --help", dir_);
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("Examples"), std::string::npos);
  EXPECT_NE(h.out.find("--contrast"), std::string::npos);
}

// In either tone space: d from the pixel as that space reads it, the paper's squaring, and the
// result encoded back the same way (block means of the dithered output within 1/255).
TEST_F(CliTest, PreprocessMatchesFloatFormulaPerBlock) {
  const scribble::Image cam = scribble::load_image(scribble::test::data_path("camera.png"));
  for (const scribble::ToneSpace space :
       {scribble::ToneSpace::kPixel, scribble::ToneSpace::kLinear}) {
    const std::string name(scribble::tone_space_name(space));
    const std::string out = path("pre-" + name + ".png");
    Result r = scribble("preprocess " + scribble::test::data_path("camera.png") + " -o " + out +
                            " --contrast 8 --tone-space " + name,
                        dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    const scribble::Image pre = scribble::load_image(out);
    ASSERT_EQ(pre.width, cam.width);
    const scribble::DensityMap d = scribble::darkness(cam, space);
    double worst = 0.0;
    for (int by = 0; by < cam.height; by += 16) {
      for (int bx = 0; bx < cam.width; bx += 16) {
        double want = 0.0, got = 0.0;
        for (int y = by; y < by + 16; ++y) {
          for (int x = bx; x < bx + 16; ++x) {
            want +=
                scribble::grey_of_darkness(std::pow((1.0 + 7.0 * d.at(x, y)) / 8.0, 2.0), space);
            got += pre.at(x, y);
          }
        }
        worst = std::max(worst, std::abs(want - got) / 256.0);
      }
    }
    EXPECT_LE(worst, 1.0 / 255.0) << name;
  }
}

TEST_F(CliTest, PreprocessBuiltInSampleAndStdout) {
  Result r = scribble("preprocess -q -o -", dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_GT(r.out.size(), 8u);
  EXPECT_EQ(r.out.substr(1, 3), "PNG");
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(CliTest, ErrorConventions) {
  expect_error(scribble("preprocess " + path("missing.png") + " -o " + path("o.png"), dir_),
               "missing.png");
  expect_error(scribble("preprocess -o " + path("nodir/o.png"), dir_), "cannot create");
  expect_error(scribble("preprocess --contrast 0 -o " + path("o.png"), dir_), "--contrast");
  expect_error(scribble("preprocess --contrast abc -o " + path("o.png"), dir_), "--contrast");
  expect_error(scribble("preprocess --exponent -1 -o " + path("o.png"), dir_), "--exponent");
  expect_error(scribble("preprocess", dir_), "output");
  expect_error(scribble("frobnicate", dir_), "usage");
  { std::ofstream(path("text.png")) << "hello"; }
  expect_error(scribble("preprocess " + path("text.png") + " -o " + path("o.png"), dir_),
               "not a PNG, JPEG or PNM image");
  { std::ofstream(path("empty.png")); }
  expect_error(scribble("preprocess " + path("empty.png") + " -o " + path("o.png"), dir_),
               "empty file");
  expect_error(scribble("preprocess --max-pixels 100 -o " + path("o.png"), dir_), "limit");
  expect_no_leftovers({"text.png", "empty.png"});
}

double number_after(const std::string& text, const std::string& key);

// Every style of the table: listed in the help, renders with equal ink, and the one-stroke
// styles come out as one stroke.
TEST_F(CliTest, RenderEveryStyleWritesSvg) {
  const Result help = scribble("render --help", dir_);
  for (const scribble::StyleInfo& info : scribble::styles()) {
    const std::string style(info.name);
    SCOPED_TRACE(style);
    EXPECT_NE(help.out.find(style), std::string::npos);
    const std::string out = path(style + ".svg");
    Result r = scribble(
        "render -o " + out + " --style " + style + " -n 300 --iterations 5 --time 0.1", dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(slurp_file(out).find("viewBox=\"0 0 512 512\""), std::string::npos);
    EXPECT_NEAR(number_after(r.err, "ink ratio "), 1.0, 0.05) << r.err;
    if (info.one_stroke) {
      EXPECT_EQ(number_after(r.err, "plot: "), 1.0) << r.err;
    }
  }
}

std::string slurp(const std::string& path) { return scribble::test::slurp_file(path); }

TEST_F(CliTest, SameSeedGivesByteIdenticalOutput) {
  for (const std::string style : {"tsp", "voronoi", "rd-loop", "stipples"}) {
    for (const char* name : {"a.svg", "b.svg"}) {
      Result r = scribble(
          "render -q -o " + path(name) + " --style " + style + " -n 500 --iterations 5 --seed 7",
          dir_);
      ASSERT_EQ(r.code, 0) << r.err;
    }
    EXPECT_EQ(slurp(path("a.svg")), slurp(path("b.svg"))) << style;
    Result other = scribble(
        "render -q -o " + path("c.svg") + " --style " + style + " -n 500 --iterations 5 --seed 8",
        dir_);
    ASSERT_EQ(other.code, 0) << other.err;
    if (style != "rd-loop") {  // recursive division has no randomness
      EXPECT_NE(slurp(path("a.svg")), slurp(path("c.svg"))) << style;
    }
  }
}

TEST_F(CliTest, RenderErrorsLeaveNoFile) {
  expect_error(scribble("render -o " + path("x.svg") + " --style nope", dir_), "--style");
  expect_error(scribble("render -o " + path("x.svg") + " -n 0", dir_), "--points");
  expect_error(scribble("render -o " + path("x.doc"), dir_), "unknown output format");
  expect_no_leftovers();
}

TEST_F(CliTest, ConnectLikeTheAppendixProgram) {
  std::ofstream(path("pts.txt")) << "10 10\n100 20\n50 90\n200 200\n300 50\n400 400\n";
  Result r =
      scribble("connect --style delaunay --bbox 0 0 512 512 -o - < " + path("pts.txt"), dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("%!PS-Adobe", 0), 0u);
  EXPECT_NE(r.out.find("%%BoundingBox: 0 0 512 512"), std::string::npos);
  EXPECT_NE(r.out.find("1 setlinecap 1 setlinejoin"), std::string::npos);
  EXPECT_NE(r.out.find("stroke"), std::string::npos);
  EXPECT_NE(r.out.find("showpage"), std::string::npos);
  std::ofstream(path("bad.txt")) << "1 2\nthree four\n";
  expect_error(scribble("connect " + path("bad.txt") + " -o " + path("o.svg"), dir_), "line 2");
  expect_no_leftovers({"pts.txt", "bad.txt"});
}

// Without a frame in the file or --bbox, the frame is the points' extent: points at negative
// coordinates are kept (moved with the frame), not dropped.
TEST_F(CliTest, ConnectKeepsPointsAtNegativeCoordinates) {
  std::ofstream(path("neg.txt")) << "1 1\n-3 2\n-5 -4\n10 3\n";
  Result r = scribble("connect " + path("neg.txt") + " --style mst -o " + path("neg.svg"), dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("4 points (0 outside the frame), 3 segments"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("moved by (5, 4)"), std::string::npos) << r.err;
  const scribble::Drawing d = scribble::read_svg_drawing(path("neg.svg"));
  EXPECT_EQ(d.width, 15.0);
  EXPECT_EQ(d.height, 7.0);
}

TEST_F(CliTest, TspSolvesTsplibAndWritesATour) {
  const auto grid = scribble::test::grid_instance(25, 40, 100, 31.0);
  std::ofstream(path("grid.tsp")) << grid.tsplib;
  Result r =
      scribble("tsp " + path("grid.tsp") + " --kicks 2000 --time 30 -o " + path("grid.tour"), dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string line = r.out + r.err;
  const auto at = line.find("length ");
  ASSERT_NE(at, std::string::npos) << line;
  const long length = std::stol(line.substr(at + 7));
  EXPECT_GE(length, grid.optimum);
  EXPECT_LE(length, grid.optimum * 103 / 100);  // within 3 %
  const std::string tour = slurp(path("grid.tour"));
  EXPECT_NE(tour.find("TOUR_SECTION"), std::string::npos);
  EXPECT_NE(tour.find("-1"), std::string::npos);
  std::ofstream(path("bad.tsp")) << "NAME: b\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\n"
                                    "NODE_COORD_SECTION\n1 0 0\n2 1\n";
  expect_error(scribble("tsp " + path("bad.tsp"), dir_), "line ");
}

TEST_F(CliTest, ChartAndEvaluateJson) {
  Result c =
      scribble("chart -o " + path("ramp.png") + " --kind ramp --width 256 --height 64", dir_);
  ASSERT_EQ(c.code, 0) << c.err;
  const scribble::Image ramp = scribble::load_image(path("ramp.png"));
  EXPECT_EQ(ramp.width, 256);
  EXPECT_EQ(ramp.height, 64);
  EXPECT_GT(ramp.at(0, 0), ramp.at(255, 0));  // darker to the right
  Result r = scribble("render " + path("ramp.png") + " -q -o " + path("ramp.svg") +
                          " --style mst -n 400 --iterations 5",
                      dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  Result e = scribble(
      "evaluate " + path("ramp.png") + " " + path("ramp.svg") + " --points 400 --json", dir_);
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(e.out.front(), '{');
  EXPECT_NE(e.out.find("\"ink_ratio\""), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("\"gamma\""), std::string::npos) << e.out;
  Result s = scribble("stats " + path("ramp.svg"), dir_);
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_NE(s.out.find("lower bound"), std::string::npos) << s.out;
}

TEST_F(CliTest, PlotterOutputs) {
  Result r = scribble(
      "render -q -o " + path("p.svg") + " --style delaunay -n 400 --iterations 5 --page a4", dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string svg = slurp(path("p.svg"));
  EXPECT_NE(svg.find("width=\"210mm\" height=\"297mm\" viewBox=\"0 0 210 297\""),
            std::string::npos);
  EXPECT_NE(svg.find("inkscape:groupmode=\"layer\""), std::string::npos);
  if (std::system("command -v rsvg-convert >/dev/null 2>&1") == 0) {
    const std::string cmd =
        "rsvg-convert -d 25.4 -p 25.4 -o " + path("p.png") + " " + path("p.svg");
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const scribble::Image img = scribble::load_image(path("p.png"));
    EXPECT_NEAR(img.width, 210, 1);  // 1 px per mm
    EXPECT_NEAR(img.height, 297, 1);
  }
  for (const char* ext : {"hpgl", "gcode"}) {
    Result p = scribble(std::string("render -q -o ") + path(std::string("p.") + ext) +
                            " --style rd-loop -n 200 --page a5",
                        dir_);
    ASSERT_EQ(p.code, 0) << p.err;
  }
  EXPECT_EQ(slurp(path("p.hpgl")).rfind("IN;", 0), 0u);
  const std::string gcode = slurp(path("p.gcode"));
  EXPECT_NE(gcode.find("G21"), std::string::npos);
  // rd-loop is one stroke: one pen-down.
  std::size_t downs = 0;
  for (auto at = gcode.find("G1 Z0"); at != std::string::npos; at = gcode.find("G1 Z0", at + 1))
    ++downs;
  EXPECT_EQ(downs, 1u);
}

// The number after `key` in `text` (e.g. "travel 160 mm"), NaN when absent.
double number_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  return at == std::string::npos ? std::nan("") : std::atof(text.c_str() + at + key.size());
}

// One plot stage: what render reports is what stats reads back from the file, and stats'
// --optimized never claims more travel or lifts than the file has.
TEST_F(CliTest, RenderAndStatsAgreeOnTravelAndTime) {
  for (const char* style : {"delaunay", "voronoi", "rd-maze", "stipples"}) {
    SCOPED_TRACE(style);
    Result r = scribble(std::string("render -o ") + path("p.svg") + " --style " + style +
                            " -n 1500 --calibrate 0 --iterations 5 --page a4 --pen-width 2",
                        dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    Result s = scribble("stats --optimized " + path("p.svg"), dir_);
    ASSERT_EQ(s.code, 0) << s.err;
    const std::string file = s.out.substr(0, s.out.find("\noptimized"));
    const std::string optimized = s.out.substr(s.out.find("\noptimized"));
    const double travel = number_after(r.err, "travel "),
                 stats_travel = number_after(file, "travel ");
    EXPECT_NEAR(stats_travel, travel, 0.005 * travel + 0.5) << r.err << "\n" << s.out;
    EXPECT_NEAR(number_after(file, "drawn "), number_after(r.err, "drawn "),
                0.005 * number_after(r.err, "drawn ") + 0.5);
    EXPECT_NEAR(number_after(file, "about "), number_after(r.err, "about "), 1.0);
    EXPECT_LE(number_after(optimized, "travel "), stats_travel + 0.05) << s.out;
    EXPECT_LE(number_after(optimized, ": "), number_after(file, ": ")) << s.out;  // strokes
    EXPECT_NE(r.err.find("pen 2 mm"), std::string::npos) << r.err;
  }
}

// connect is plotted like render: on a page, with the pen's width.
TEST_F(CliTest, ConnectOnAPageWithAPen) {
  std::ofstream pts(path("pts.txt"));
  for (int i = 0; i < 300; ++i) pts << (i * 37) % 500 + 3 << ' ' << (i * 91) % 500 + 5 << '\n';
  pts.close();
  Result r = scribble("connect " + path("pts.txt") +
                          " --style delaunay --page a4 --pen-width 0.5 -o " + path("x.svg"),
                      dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  const scribble::Drawing d = scribble::read_svg_drawing(path("x.svg"));
  EXPECT_DOUBLE_EQ(d.width, 210.0);
  EXPECT_NEAR(d.line_width, 0.5, 1e-6);  // page units are mm
  EXPECT_NE(r.err.find("pen lifts"), std::string::npos) << r.err;
  expect_error(
      scribble("connect " + path("pts.txt") + " --bbox 0 0 512 512 --page a4 -o " + path("y.eps"),
               dir_),
      "--bbox");
}

TEST_F(CliTest, ConnectEpsRendersWithGhostscript) {
  if (std::system("command -v gs >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ghostscript";
  std::ofstream pts(path("pts.txt"));
  for (int i = 0; i < 200; ++i) pts << (i * 37) % 500 + 3 << ' ' << (i * 91) % 500 + 5 << '\n';
  pts.close();
  Result r = scribble(
      "connect --style voronoi --bbox 0 0 512 512 -o " + path("v.eps") + " " + path("pts.txt"),
      dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string gs =
      "gs -q -dBATCH -dNOPAUSE -dSAFER -sDEVICE=pnggray -r36 -dEPSCrop -sOutputFile=" +
      path("v.png") + " " + path("v.eps") + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(gs.c_str()), 0);
  const scribble::Image img = scribble::load_image(path("v.png"));
  double ink = 0.0;
  for (float g : img.grey) ink += 1.0 - g;
  EXPECT_GT(ink, 10.0);  // the net is visible
}

}  // namespace
