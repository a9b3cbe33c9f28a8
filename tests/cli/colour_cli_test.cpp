// scribble render --pens / --pen-file end to end: one layer per pen in every vector format, a
// composite PNG, per-pen reports, and one-line errors that leave no file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli/run.hpp"
#include "scribble/image.hpp"
#include "support/synthetic.hpp"

namespace {

namespace fs = std::filesystem;
using scribble::test::Result;
using scribble::test::slurp_file;

class ColourCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scribble::test::temp_dir();
    // 64 x 48: red left, blue right, white top band.
    std::vector<std::uint8_t> rgb;
    for (int y = 0; y < 48; ++y) {
      for (int x = 0; x < 64; ++x) {
        const bool white = y < 12, left = x < 32;
        rgb.insert(rgb.end(), {static_cast<std::uint8_t>(white || left ? 255 : 40),
                               static_cast<std::uint8_t>(white ? 255 : 60),
                               static_cast<std::uint8_t>(white || !left ? 255 : 50)});
      }
    }
    scribble::write_rgb_png(rgb, 64, 48, path("in.png"));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  Result run(const std::string& args) { return scribble::test::run_scribble(args, dir_); }
  std::string dir_;
};

TEST_F(ColourCli, CmykWritesALayerPerPenAndReportsEachPen) {
  const Result r = run("render " + path("in.png") + " -o " + path("c.svg") +
                       " --pens cmyk -n 400 --calibrate 1 --evaluate");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string svg = slurp_file(path("c.svg"));
  EXPECT_NE(svg.find("mix-blend-mode:multiply"), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"#e0007a\""), std::string::npos);  // magenta draws the red
  EXPECT_NE(r.err.find("pen magenta:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pen cyan:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("colour at sigma"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pen magenta plot:"), std::string::npos) << r.err;
  for (const char* ext : {"png", "pdf", "hpgl", "gcode"}) {
    SCOPED_TRACE(ext);
    const std::string out = path(std::string("c.") + ext);
    const Result w = run("render -q " + path("in.png") + " -o " + out + " --pens cmy -n 300 " +
                         "--calibrate 0 --style stipples");
    ASSERT_EQ(w.code, 0) << w.err;
    EXPECT_GT(fs::file_size(out), 100u);
  }
  EXPECT_NE(slurp_file(path("c.hpgl")).find("SP2;"), std::string::npos);
  scribble::LoadOptions lo;
  lo.keep_colour = true;
  const scribble::Image png = scribble::load_image(path("c.png"), lo);
  EXPECT_EQ(png.rgb.size(), 3u * png.grey.size());
}

TEST_F(ColourCli, PenFileGivesNamedLayersAndSameSeedSameFile) {
  std::ofstream(path("pens.txt")) << "# two pens\nruby #c01030\nnavy #102060\n";
  for (const char* name : {"a.svg", "b.svg"}) {
    const Result r = run("render -q " + path("in.png") + " -o " + path(name) + " --pen-file " +
                         path("pens.txt") + " -n 300 --calibrate 0 --seed 3");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::string a = slurp_file(path("a.svg"));
  EXPECT_EQ(a, slurp_file(path("b.svg")));
  EXPECT_NE(a.find("inkscape:label=\"1 ruby\""), std::string::npos);
  EXPECT_NE(a.find("inkscape:label=\"2 navy\""), std::string::npos);
}

TEST_F(ColourCli, LinearToneSpaceDrawsMoreInkForMidTones) {
  // A mid grey: linear light asks for ~78 % ink where pixel values ask for 50 %.
  std::vector<std::uint8_t> grey(64 * 48 * 3, 128);
  scribble::write_rgb_png(grey, 64, 48, path("grey.png"));
  double ink[2];
  int k = 0;
  for (const char* space : {"pixel", "linear"}) {
    const Result r = run("render " + path("grey.png") + " -o " + path("g.png") +
                         " --style stipples -n 200 --calibrate 0 --tone-space " + space);
    ASSERT_EQ(r.code, 0) << r.err;
    const scribble::Image out = scribble::load_image(path("g.png"));
    double sum = 0.0;
    for (float v : out.grey) sum += 1.0 - v;
    ink[k++] = sum / static_cast<double>(out.grey.size());
  }
  EXPECT_NEAR(ink[0], 0.5, 0.05);
  EXPECT_NEAR(ink[1], 0.78, 0.06);
}

// evaluate reads a colour render back: Delta E at two sigmas, and each pen's ink against the
// photo's separation into the same pens (equal ink per pen, within 2 %).
TEST_F(ColourCli, EvaluateMeasuresAColourFileInColour) {
  ASSERT_EQ(run("render -q " + path("in.png") + " -o " + path("c.svg") +
                " --pens cmyk -n 400 --calibrate 1")
                .code,
            0);
  const Result r = run("evaluate " + path("in.png") + " " + path("c.svg") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"de2000_mean\""), std::string::npos) << r.out;
  std::size_t at = 0;
  int pens = 0;
  while ((at = r.out.find("\"ink_ratio\": ", at)) != std::string::npos) {
    at += 13;
    EXPECT_NEAR(std::stod(r.out.substr(at)), 1.0, 0.02) << r.out;
    ++pens;
  }
  EXPECT_GE(pens, 2);  // magenta and cyan at least (red and blue halves)
  // The same drawing in black is measured as tone, in the tone space the file records.
  const Result g = run("render -q " + path("in.png") + " -o " + path("g.svg") + " -n 300");
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_NE(slurp_file(path("g.svg")).find("data-scribble-tone-space=\"linear\""),
            std::string::npos);
  const Result t = run("evaluate " + path("in.png") + " " + path("g.svg"));
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("linear (recorded in the file)"), std::string::npos) << t.out;
  const Result p = run("evaluate " + path("in.png") + " " + path("g.svg") + " --tone-space pixel");
  EXPECT_NE(p.out.find("pixel (--tone-space)"), std::string::npos) << p.out;
  scribble::test::expect_one_line_error(
      run("evaluate " + path("in.png") + " " + path("c.svg") + " --patches"), "--patches");
  std::ofstream(path("odd.svg")) << "<svg viewBox=\"0 0 64 48\"><path d=\"M0 0L9 9\" "
                                    "stroke=\"rgb(1,2,3)\"/></svg>";
  scribble::test::expect_one_line_error(run("evaluate " + path("in.png") + " " + path("odd.svg")),
                                        "rgb(1,2,3)");
}

TEST_F(ColourCli, BadPensAreOneLineErrorsAndLeaveNoFile) {
  std::ofstream(path("bad.txt")) << "ruby #c01030\nnavy\n";
  const std::string out = path("x.svg");
  const struct {
    std::string args, needle;
  } cases[] = {
      {"--pens chartreuse", "--pens"},
      {"--pens '#fff'", "white"},
      {"--pens cyan,cyan", "twice"},
      {"--pen-file " + path("bad.txt"), "line 2"},
      {"--pen-file " + path("missing.txt"), "missing.txt"},
      {"--pens cmyk --pen-file " + path("bad.txt"), "--pen-file"},
      {"--pens cmyk --format eps", "EPS"},
      {"--tone-space lenear", "--tone-space"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    const Result r = run("render " + path("in.png") + " -o " + out + " -n 200 " + c.args);
    scribble::test::expect_one_line_error(r, c.needle);
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
