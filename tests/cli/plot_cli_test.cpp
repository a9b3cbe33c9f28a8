// The last metre of plotting, through the command line: pages and lengths in their units, pen
// dots, G-code dialects, numbered layers, page plots measured again, and warnings.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run.hpp"
#include "scribble/evaluate.hpp"
#include "scribble/image.hpp"
#include "scribble/svg_read.hpp"
#include "support/synthetic.hpp"

namespace {

namespace fs = std::filesystem;
using scribble::test::Result;
using scribble::test::slurp_file;

class PlotCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scribble::test::temp_dir();
    std::ofstream pts(path("pts.txt"));
    for (int i = 0; i < 300; ++i) pts << (i * 37) % 500 + 3 << ' ' << (i * 91) % 500 + 5 << '\n';
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  Result run(const std::string& args) const { return scribble::test::run_scribble(args, dir_); }
  std::string dir_;
};

// The physical size of an SVG's page, in mm.
std::pair<double, double> svg_size_mm(const std::string& file) {
  const scribble::SvgFile svg = scribble::read_svg_file(file);
  return {svg.drawing.width * svg.mm_per_unit, svg.drawing.height * svg.mm_per_unit};
}

TEST_F(PlotCliTest, PagesMarginsAndPensInTheirUnits) {
  struct Case {
    const char* flags;
    double w, h;
  };
  for (const Case& c : {Case{"--page a6 --pen-width 0.3mm --margin 1cm", 105, 148},
                        Case{"--page a0 --pen-width 0.05in", 841, 1189},
                        Case{"--page 11x17in --margin 0.5in", 279.4, 431.8},
                        Case{"--page A4 --landscape --margin '1cm 2cm 3cm'", 297, 210},
                        Case{"--page a6 --svg-unit px", 105, 148},
                        Case{"--page letter --svg-unit in --rotate 90", 215.9, 279.4}}) {
    SCOPED_TRACE(c.flags);
    const Result r =
        run("connect " + path("pts.txt") + " --style mst " + c.flags + " -o " + path("p.svg"));
    ASSERT_EQ(r.code, 0) << r.err;
    const auto [w, h] = svg_size_mm(path("p.svg"));
    EXPECT_NEAR(w, c.w, 0.01);
    EXPECT_NEAR(h, c.h, 0.01);
  }
  // px: the width attribute is CSS pixels (96 per inch), which saxi and others read as such.
  ASSERT_EQ(
      run("connect " + path("pts.txt") + " --page a6 --svg-unit px -o " + path("px.svg")).code, 0);
  EXPECT_NE(slurp_file(path("px.svg")).find("width=\"396.85px\""), std::string::npos);
  // The summary speaks the page's unit.
  const Result in = run("connect " + path("pts.txt") + " --page letter -o " + path("l.svg"));
  EXPECT_NE(in.err.find(" in, travel"), std::string::npos) << in.err;
}

TEST_F(PlotCliTest, BadLengthsAndPagesAreOneLineErrorsWithAHint) {
  scribble::test::expect_one_line_error(
      run("connect " + path("pts.txt") + " --pen-width 0.3furlong -o " + path("x.svg")),
      "--pen-width");
  scribble::test::expect_one_line_error(
      run("connect " + path("pts.txt") + " --page a44 -o " + path("x.svg")), "did you mean 'a4'");
  scribble::test::expect_one_line_error(
      run("connect " + path("pts.txt") + " --page a4 --margin 11cm -o " + path("x.svg")),
      "--margin");
  scribble::test::expect_one_line_error(
      run("connect " + path("pts.txt") + " --page a4 --rotate 45 -o " + path("x.svg")), "--rotate");
  scribble::test::expect_one_line_error(
      run("connect " + path("pts.txt") + " --gcode-dialect grbl-srvo -o " + path("x.gcode")),
      "did you mean 'grbl-servo'");
  // Values that would silently mean something else, or write a file a machine misreads.
  struct Bad {
    const char* flags;
    const char* needle;
  };
  for (const Bad& b :
       {Bad{"--pen-width 0", "--pen-width"}, Bad{"--width 0mm", "--width"},
        Bad{"--page a5 --svg-unit m", "--svg-unit"}, Bad{"--page a5 --margin '1,,2'", "--margin"},
        Bad{"--page a5 --rotate 0x5a", "--rotate"}, Bad{"--page a5 --align top-bottom", "--align"},
        Bad{"--page a5 --dpi 0.001", "--dpi"},
        Bad{"--page a5 --pen-width 0.3 --line-width 2", "--line-width"},
        Bad{"--page a5 --pen-width 100mm", "--pen-width"},
        Bad{"--page a5 --gcode-pen-down ''", "--gcode-pen-down"},
        Bad{"--page a5 --gcode-pen-down 'M3 (oops'", "--gcode-pen-down"},
        Bad{"--page a5 --gcode-feed 0.4", "--gcode-feed"},
        Bad{"--page a5 --gcode-dwell 0.0001", "--gcode-dwell"}}) {
    SCOPED_TRACE(b.flags);
    scribble::test::expect_one_line_error(
        run("connect " + path("pts.txt") + " --style mst " + b.flags + " -o " + path("x.gcode")),
        b.needle);
  }
  // A preview bigger than the memory budget is refused before it is drawn.
  scribble::test::expect_one_line_error(run("--max-memory 50M connect " + path("pts.txt") +
                                            " --page a4 --dpi 600 -o " + path("x.png")),
                                        "--max-memory");
  EXPECT_FALSE(fs::exists(path("x.svg")));
  EXPECT_FALSE(fs::exists(path("x.gcode")));
  EXPECT_FALSE(fs::exists(path("x.png")));
}

// A page plot whose recorded placement does not fit its page is refused, not measured as
// a blank.
TEST_F(PlotCliTest, PlacementsOffThePageAreRefused) {
  ASSERT_EQ(run("connect " + path("pts.txt") + " --page a5 -o " + path("p.svg")).code, 0);
  const std::string text = slurp_file(path("p.svg"));
  const std::regex placement("data-scribble-placement=\"[^\"]*\"");
  for (const char* bad : {"512 512 0.5 10 41 0", "512 512 0.25 200 41 0", "512 512 1e-6 10 41 0",
                          "512 512 0.25 10 41 45"}) {
    SCOPED_TRACE(bad);
    std::ofstream(path("bad.svg")) << std::regex_replace(
        text, placement, "data-scribble-placement=\"" + std::string(bad) + "\"");
    scribble::test::expect_one_line_error(run("evaluate " + path("bad.svg")),
                                          "data-scribble-placement");
  }
}

// Stipples plotted with a pen: no <circle>, one tap per dot; dots wider than the pen are
// spirals whose pen path stays inside the dot.
TEST_F(PlotCliTest, PenDotsAreTapsOrSpiralsInsideTheDot) {
  Result r = run("render -q --calibrate 0 --style stipples --page a6 --pen-width 2.5mm -o " +
                 path("t.svg"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = slurp_file(path("t.svg"));
  EXPECT_EQ(text.find("<circle"), std::string::npos);
  const scribble::Drawing taps = scribble::read_svg_drawing(path("t.svg"));
  EXPECT_TRUE(taps.dots.empty());
  ASSERT_GT(taps.lines.size(), 200u);
  EXPECT_NEAR(taps.line_width, 2.5, 1e-9);
  for (const scribble::Polyline& l : taps.lines) {
    for (const scribble::Point& p : l.points) ASSERT_TRUE(p == l.points[0]);
  }
  r = run("render -q --calibrate 0 --style stipples --page a6 --pen-width 1mm --dot-size 3mm -o " +
          path("s.svg"));
  ASSERT_EQ(r.code, 0) << r.err;
  const scribble::Drawing spirals = scribble::read_svg_drawing(path("s.svg"));
  ASSERT_GT(spirals.lines.size(), 100u);
  for (const scribble::Polyline& l : spirals.lines) {
    double reach = 0.0;  // a spiral starts at its dot's centre
    for (const scribble::Point& p : l.points) reach = std::max(reach, distance(p, l.points[0]));
    // The file rounds each coordinate to 0.005 mm: the distance moves by up to 0.015 mm.
    EXPECT_LE(reach, 0.5 * (3.0 - 1.0) + 0.015);
    EXPECT_GT(reach, 0.5 * (3.0 - 1.0) - 0.015);
  }
  // Screen previews may keep circles; so may a plot asked for them.
  ASSERT_EQ(
      run("render -q --calibrate 0 --style stipples --page a6 --pen-width 2.5mm --pen-circles -o " +
          path("c.svg"))
          .code,
      0);
  EXPECT_NE(slurp_file(path("c.svg")).find("<circle"), std::string::npos);
}

// evaluate measures a page plot (turned, aligned, with uneven margins) against its image and
// finds the tone of the same drawing rendered in pixels.
TEST_F(PlotCliTest, EvaluateMeasuresPagePlotsLikePixelFrames) {
  const std::string image = scribble::test::data_path("camera.png");
  const std::string common = "render -q " + image + " -n 1500 --style tsp --kicks 0 ";
  ASSERT_EQ(run(common + "-o " + path("f.svg")).code, 0);
  const Result r = run(common + "--page a4 --margin '1cm 2cm 3cm 4cm' --align top --rotate 90 -o " +
                       path("p.svg"));
  ASSERT_EQ(r.code, 0) << r.err;
  const scribble::DensityMap target = scribble::darkness(scribble::load_image(image));
  scribble::EvalOptions eo;
  eo.point_count = 1500;
  const scribble::ToneReport pixels =
      scribble::evaluate(scribble::read_svg_drawing(path("f.svg")), target, eo);
  const scribble::SvgFile page = scribble::read_svg_file(path("p.svg"));
  ASSERT_TRUE(page.placement.has_value());
  EXPECT_EQ(page.placement->rotate, 90);
  const scribble::ToneReport placed =
      scribble::evaluate(scribble::source_drawing(page), target, eo);
  ASSERT_EQ(pixels.per_sigma.size(), placed.per_sigma.size());
  for (std::size_t k = 0; k < pixels.per_sigma.size(); ++k) {
    EXPECT_NEAR(placed.per_sigma[k].gamma, pixels.per_sigma[k].gamma, 0.005);
    EXPECT_NEAR(placed.per_sigma[k].mae, pixels.per_sigma[k].mae, 0.0005);
  }
  EXPECT_NEAR(placed.ink_ratio, pixels.ink_ratio, 0.005);
  const Result e = run("evaluate " + image + " " + path("p.svg"));
  EXPECT_EQ(e.code, 0) << e.err;
  const Result s = run("stats " + path("p.svg"));
  EXPECT_EQ(s.code, 0) << s.err;
  EXPECT_NE(s.out.find("line width"), std::string::npos);
}

// Layers carry their number first (vpype, the AxiDraw extension), then a name.
TEST_F(PlotCliTest, LayersAreNumbered) {
  ASSERT_EQ(run("connect " + path("pts.txt") +
                " --style mst --page a5 --layer-split-length 40cm -o " + path("l.svg"))
                .code,
            0);
  const std::string text = slurp_file(path("l.svg"));
  const std::regex label("inkscape:label=\"([0-9]+) ([a-z]+)\"");
  int expected = 1;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), label);
       it != std::sregex_iterator(); ++it, ++expected) {
    EXPECT_EQ(std::stoi((*it)[1]), expected);
    EXPECT_EQ((*it)[2], "black");
  }
  EXPECT_GT(expected, 2) << "several layers";
  ASSERT_EQ(run("connect " + path("pts.txt") + " --style stipples -o " + path("d.svg")).code, 0);
  EXPECT_NE(slurp_file(path("d.svg")).find("inkscape:label=\"1 dots\""), std::string::npos);
}

TEST_F(PlotCliTest, PngPreviewsOfPagesAreLegible) {
  ASSERT_EQ(run("connect " + path("pts.txt") + " --page a6 -o " + path("p.png")).code, 0);
  scribble::Image img = scribble::load_image(path("p.png"));
  EXPECT_NEAR(img.width, 105 / 25.4 * 150, 1.5);  // 150 dpi by default on a page
  EXPECT_NEAR(img.height, 148 / 25.4 * 150, 1.5);
  ASSERT_EQ(run("connect " + path("pts.txt") + " --page a6 --dpi 300 -o " + path("q.png")).code, 0);
  img = scribble::load_image(path("q.png"));
  EXPECT_NEAR(img.width, 105 / 25.4 * 300, 1.5);
}

TEST_F(PlotCliTest, IgnoredAndOverriddenFlagsAreSaid) {
  Result r = run("connect " + path("pts.txt") + " --margin 5mm --landscape -o " + path("x.svg"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("scribble: warning: --margin has no effect without --page\n"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("warning: --landscape has no effect"), std::string::npos);
  r = run("connect " + path("pts.txt") + " --gcode-feed 900 --dpi 200 -o " + path("x.svg"));
  EXPECT_NE(r.err.find("warning: --gcode-feed only applies to G-code output"), std::string::npos);
  EXPECT_NE(r.err.find("warning: --dpi only applies to PNG output"), std::string::npos);
  r = run("render -n 500 --page a6 --pen-width 3mm -o " + path("x.svg"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: --points is not used"), std::string::npos) << r.err;
  r = run("connect " + path("pts.txt") + " --page a6 -o " + path("y.svg"));
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
}

// Every pen move of every G-code dialect lies on the page, with the dialect's own commands.
TEST_F(PlotCliTest, GcodeDialectsStayOnThePage) {
  struct Case {
    const char* flags;
    const char* pen_down;
    const char* dwell;  // "" = none
    bool travel_f;
  };
  for (const Case& c :
       {Case{"", "G1 Z0 F600", "", false},
        Case{"--gcode-dialect grbl-servo", "M3 S1000", "G4 P0.15", false},
        Case{"--gcode-dialect marlin", "G1 Z0 F600", "", true},
        Case{"--gcode-dialect marlin-servo --gcode-dwell 0.3", "M280 P0 S30", "G4 P300", true},
        Case{"--gcode-dialect grbl-z --gcode-origin top-right --gcode-mirror x", "G1 Z0 F600", "",
             false}}) {
    SCOPED_TRACE(c.flags);
    const Result r = run("connect " + path("pts.txt") + " --style mst --page a5 " + c.flags +
                         " --layer-split-length 50cm --gcode-park 5,7 -o " + path("g.gcode"));
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream in(slurp_file(path("g.gcode")));
    std::string line;
    int downs = 0, dwells = 0, pauses = 0;
    bool parked = false;
    const bool marlin_servo = std::string(c.flags).find("marlin-servo") != std::string::npos;
    for (std::string previous; std::getline(in, line); previous = line) {
      if (line == c.pen_down) ++downs;
      // Marlin reads one command per line: the wait for the queued moves is a line of its own.
      if (marlin_servo && line.rfind("M280", 0) == 0) {
        EXPECT_EQ(previous, "M400");
      }
      if (*c.dwell && line == c.dwell) ++dwells;
      if (line == "M0") {
        ++pauses;
        EXPECT_TRUE(parked) << "the pen waits at the park position";
      }
      parked = line.rfind("G0 X5 Y7", 0) == 0;
      if (line.rfind("G0 X", 0) == 0) {
        EXPECT_EQ(line.find(" F") != std::string::npos, c.travel_f) << line;
      }
      if (line.rfind("G0 X", 0) != 0 && line.rfind("G1 X", 0) != 0) continue;
      double x = 0, y = 0;
      ASSERT_EQ(std::sscanf(line.c_str() + 2, " X%lf Y%lf", &x, &y), 2) << line;
      if (parked) continue;
      EXPECT_GE(x, 0.0) << line;
      EXPECT_LE(x, 148.0) << line;
      EXPECT_GE(y, 0.0) << line;
      EXPECT_LE(y, 210.0) << line;
    }
    EXPECT_GT(downs, 0);
    if (*c.dwell) {
      EXPECT_EQ(dwells, 2 * downs + 1) << "after every pen move";
    }
    EXPECT_GT(pauses, 0) << "pen changes between layers";
    EXPECT_TRUE(parked) << "ends parked";
  }
}

}  // namespace
