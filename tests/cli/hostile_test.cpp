// Hostile inputs across commands: each case asserts the exit code, the one-line message
// "scribble: <what>: <why>", and that no output (or temporary) file is left behind.
// Degenerate-but-valid inputs assert a clean success instead.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/encode.hpp"
#include "support/synthetic.hpp"

namespace {

namespace fs = std::filesystem;

struct Case {
  const char* name;
  const char* args;    // {d} is replaced by the temp directory
  const char* needle;  // expected in the message; nullptr: the command must succeed
};

std::string expand(std::string s, const std::string& dir) {
  for (auto at = s.find("{d}"); at != std::string::npos; at = s.find("{d}")) s.replace(at, 3, dir);
  return s;
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

class HostileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scribble::test::temp_dir();
    write_file(dir_ + "/empty.png", "");
    write_file(dir_ + "/text.png", "this is not an image\n");
    write_file(dir_ + "/huge.pgm", "P5 100000 100000 255\n");
    write_file(dir_ + "/white.pgm",
               "P2 4 4 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255\n");
    write_file(dir_ + "/one.pgm", "P2 1 1 255 0\n");
    write_file(dir_ + "/tiny.pgm",
               "P2 4 4 255 0 10 20 30 40 50 60 70 80 90 100 110 120 130 140 150\n");
    std::string strip = "P5 4000 1 255\n";
    for (int i = 0; i < 4000; ++i) strip += static_cast<char>(i % 256);
    write_file(dir_ + "/strip.pgm", strip);
    std::string tall = "P5 1 100000 255\n";
    for (int i = 0; i < 100000; ++i) tall += static_cast<char>(i % 200);
    write_file(dir_ + "/tall.pgm", tall);
    std::string png = "\x89PNG\r\n\x1a\n";
    png += std::string("\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\0\0\0\0", 21);
    write_file(dir_ + "/truncated.png", png);
    write_file(dir_ + "/pts_bad.txt", "1 2\n3 four\n");
    write_file(dir_ + "/pts_nan.txt", "1 2\nnan 3\n");
    write_file(dir_ + "/pts_empty.txt", "# nothing\n");
    write_file(dir_ + "/pts_same.txt", "5 5\n5 5\n5 5\n");
    write_file(dir_ + "/pts_line.txt", "1 1\n2 2\n3 3\n4 4\n");
    write_file(dir_ + "/pts_outside.txt",
               "# scribble points 10 10 5\n1 1\n5 5\n2 8\n50 50\n-3 2\n");
    write_file(
        dir_ + "/bad.tsp",
        "NAME: x\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 x 1\n");
    write_file(dir_ + "/bad.svg",
               "<svg viewBox=\"0 0 10 10\"><path d=\"M 1 1 L 2\" stroke-width=\"1\"/></svg>");
    write_file(dir_ + "/pts_negative.txt", "1 1\n-3 2\n-5 -4\n10 3\n");
    write_file(dir_ + "/comment.pgm", std::string("P5 2 2 255#comment\n\x00\x40\x80\xff", 23));
    write_file(dir_ + "/overflow.tsp",
               "NAME: x\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n"
               "1 1e308 0\n2 -1e308 1\n3 0 1e308\nEOF\n");
    scribble::test::Bytes grey(64 * 64);
    for (std::size_t i = 0; i < grey.size(); ++i) grey[i] = static_cast<std::uint8_t>(i * 7);
    const scribble::test::Bytes jpeg = scribble::test::encode_jpeg(64, 64, 1, grey);
    write_file(dir_ + "/whole.jpg", std::string(jpeg.begin(), jpeg.end()));
    write_file(dir_ + "/truncated.jpg", std::string(jpeg.begin(), jpeg.begin() + jpeg.size() / 2));
    write_file(dir_ + "/ctl\x1b[2Jname\x07.png", "junk");
    fs::create_directory(dir_ + "/adir");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::set<std::string> files() const {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.insert(e.path().filename().string());
    return out;
  }
  std::string dir_;
};

const Case kCases[] = {
    {"missing input", "preprocess {d}/nope.png -o {d}/out.png", "nope.png"},
    {"directory as input", "preprocess {d}/adir -o {d}/out.png", "directory"},
    {"zero-byte image", "preprocess {d}/empty.png -o {d}/out.png", "empty file"},
    {"text named .png", "preprocess {d}/text.png -o {d}/out.png", "not a PNG, JPEG or PNM"},
    {"truncated PNG", "preprocess {d}/truncated.png -o {d}/out.png", "PNG"},
    {"huge declared size", "preprocess {d}/huge.pgm -o {d}/out.png", "limit"},
    {"contrast zero", "preprocess --contrast 0 -o {d}/out.png", "--contrast"},
    {"contrast nan", "preprocess --contrast nan -o {d}/out.png", "--contrast"},
    {"negative exponent", "preprocess --exponent -1 -o {d}/out.png", "--exponent"},
    {"unwritable output", "preprocess -o {d}/adir/no/out.png", "cannot create"},
    {"zero points", "render -n 0 -o {d}/out.svg", "--points"},
    {"negative points", "render -n -5 -o {d}/out.svg", "--points"},
    {"absurd points", "render -n 999999999999 -o {d}/out.svg", "--points"},
    {"unknown style", "render --style sketchy -o {d}/out.svg", "--style"},
    {"unknown format", "render -o {d}/out.docx", "unknown output format"},
    {"all-white image", "render {d}/white.pgm -n 10 -o {d}/out.svg", "no ink"},
    {"negative line width", "render --line-width -1 -o {d}/out.svg", "--line-width"},
    {"unknown page", "render --page a9 -o {d}/out.svg -n 50", "--page"},
    {"margin too big", "render --page a4 --margin 500 -o {d}/out.svg -n 50", "--margin"},
    {"negative pen", "render --pen-width -0.3 -o {d}/out.svg -n 50", "--pen-width"},
    {"zero travel speed", "render --travel-speed 0 -o {d}/out.svg -n 50", "--travel-speed"},
    {"too many passes", "render --calibrate 11 -o {d}/out.svg -n 50", "--calibrate"},
    {"pen and line width", "render --pen-width 0.3 --line-width 2 -o {d}/out.svg", "--line-width"},
    {"memory budget", "--max-memory 100M render -n 100000 -o {d}/out.svg", "--max-memory"},
    {"colour preview over the memory budget",
     "-q --max-memory 200M render --pens cmyk -n 400 --calibrate 0 --page a4 --dpi 1200 -o "
     "{d}/out.png",
     "--max-memory"},
    {"bad memory size", "--max-memory lots render -n 10 -o {d}/out.svg", "--max-memory"},
    {"stipple zero points", "stipple -n 0 -o {d}/out.txt", "--points"},
    {"stipple all white", "stipple {d}/white.pgm -n 5 -o {d}/out.txt", "ink"},
    {"stipple unknown method", "stipple --method magic -n 5 -o {d}/out.txt", "--method"},
    {"malformed point file", "connect {d}/pts_bad.txt -o {d}/out.svg", "line 2"},
    {"NaN point", "connect {d}/pts_nan.txt -o {d}/out.svg", "line 2"},
    {"empty point file", "connect {d}/pts_empty.txt -o {d}/out.svg", "no points"},
    {"inverted bbox", "connect {d}/pts_line.txt --bbox 10 10 0 0 -o {d}/out.eps", "--bbox"},
    {"rd style on points", "connect {d}/pts_line.txt --style rd-edges -o {d}/out.svg", "rd-edges"},
    {"missing TSPLIB", "tsp {d}/nope.tsp", "nope.tsp"},
    {"malformed TSPLIB", "tsp {d}/bad.tsp -o {d}/out.tour", "bad.tsp"},
    {"malformed SVG", "evaluate {d}/one.pgm {d}/bad.svg", "bad.svg"},
    {"missing rendering", "evaluate {d}/one.pgm {d}/nope.svg", "nope.svg"},
    {"unknown chart", "chart --kind zebra -o {d}/out.png", "--kind"},
    // Numbers no output format can hold, and options out of range (issue 14, classes 1, 6).
    {"astronomic width", "render -n 50 --width 1e300 -o {d}/out.svg", "--width"},
    {"NaN width", "render -n 50 --width nan -o {d}/out.svg", "--width"},
    {"NaN pen", "render -n 50 --pen-width nan -o {d}/out.svg", "--pen-width"},
    {"astronomic pen", "render --pen-width 1e9 -o {d}/out.svg", "--pen-width"},
    {"pen wider than the drawing", "render --width 100 --pen-width 50 -o {d}/out.svg",
     "--pen-width"},
    {"pen too thin to draw", "render --page a4 --pen-width 1e-9 -o {d}/out.svg", "--pen-width"},
    {"negative seed", "render -n 50 --seed -1 -o {d}/out.svg", "--seed"},
    {"seed 2^64", "render -n 50 --seed 18446744073709551616 -o {d}/out.svg", "--seed"},
    {"seed not a number", "stipple -n 50 --seed 1e3 -o {d}/out.txt", "--seed"},
    {"negative feed", "render -n 50 --gcode-feed -5 -o {d}/out.gcode", "--gcode-feed"},
    {"zero travel feed", "render -n 50 --gcode-travel-feed 0 -o {d}/out.gcode", "--gcode-travel"},
    {"NaN pen lift", "render -n 50 --pen-lift nan -o {d}/out.svg", "--pen-lift"},
    {"zero max pixels", "--max-pixels 0 render -o {d}/out.svg", "positive integer"},
    {"memory budget in preprocess", "--max-memory 1M preprocess -o {d}/out.png", "--max-memory"},
    {"memory budget in evaluate", "--max-memory 1M evaluate {d}/tiny.pgm {d}/bad.svg",
     "--max-memory"},
    {"unknown --format", "connect {d}/pts_line.txt --format docx -o -", "--format: unknown"},
    {"render --format", "render -n 50 --format docx -o {d}/out.svg", "--format: unknown"},
    // Results that would be silently wrong (class 7).
    {"TSPLIB overflow", "tsp {d}/overflow.tsp -o {d}/out.tour", "overflow"},
    {"truncated JPEG", "preprocess {d}/truncated.jpg -o {d}/out.png", "Premature end"},
    {"all points outside the frame",
     "connect {d}/pts_outside.txt --bbox 100 100 200 200 -o {d}/out.eps", "inside the frame"},
    // Untrusted bytes in names (class 8): escaped in the one-line message.
    {"control bytes in a name", "preprocess {d}/ctl*name*.png -o {d}/out.png", "\\x1b[2Jname\\x07"},
    {"control bytes in a missing name",
     "preprocess \"$(printf 'a\\033]0;x\\007\\nb')\" -o {d}/out.png", "a\\x1b]0;x\\x07\\x0ab"},
    // Degenerate but valid: documented results, exit 0.
    {"PNM comment after maxval", "preprocess {d}/comment.pgm -o {d}/out.svg", nullptr},
    {"whole JPEG", "preprocess {d}/whole.jpg -o {d}/out.svg", nullptr},
    {"negative point coordinates", "connect {d}/pts_negative.txt --style mst -o {d}/out.svg",
     nullptr},
    {"single-pixel image", "render {d}/one.pgm -n 5 --style delaunay -o {d}/out.svg", nullptr},
    {"more points than pixels", "render {d}/tiny.pgm -n 100 --style mst -o {d}/out.svg", nullptr},
    {"4000x1 image", "render {d}/strip.pgm -n 200 --style voronoi -o {d}/out.svg", nullptr},
    {"1x100000 image", "render {d}/tall.pgm -n 300 --style rd-edges -o {d}/out.svg", nullptr},
    {"1x100000 stipples",
     "render {d}/tall.pgm -n 100 --style delaunay --iterations 3 -o {d}/out.svg", nullptr},
    {"identical points", "connect {d}/pts_same.txt --style delaunay -o {d}/out.svg", nullptr},
    {"collinear points", "connect {d}/pts_line.txt --style voronoi -o {d}/out.svg", nullptr},
    {"points outside frame", "connect {d}/pts_outside.txt --style mst -o {d}/out.svg", nullptr},
};

TEST_F(HostileTest, EveryCaseFailsCleanlyOrSucceeds) {
  const std::set<std::string> before = files();
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    const std::string out = dir_ + "/../" + fs::path(dir_).filename().string() + ".stdout";
    const std::string err = dir_ + "/../" + fs::path(dir_).filename().string() + ".stderr";
    const std::string cmd = std::string(SCRIBBLE_BINARY) + " " + expand(c.args, dir_) + " >" + out +
                            " 2>" + err + " </dev/null";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal: " << c.args;
    std::ifstream e(err);
    std::stringstream ss;
    ss << e.rdbuf();
    const std::string message = ss.str();
    fs::remove(out);
    fs::remove(err);
    if (c.needle == nullptr) {
      EXPECT_EQ(WEXITSTATUS(status), 0) << c.args << "\n" << message;
      fs::remove(dir_ + "/out.svg");
      continue;
    }
    EXPECT_EQ(WEXITSTATUS(status), 2) << c.args << "\n" << message;
    EXPECT_EQ(message.rfind("scribble: ", 0), 0u) << message;
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
    EXPECT_NE(message.find(c.needle), std::string::npos) << c.args << "\n" << message;
    EXPECT_EQ(files(), before) << "output or temp file left behind by: " << c.args;
  }
}

}  // namespace
