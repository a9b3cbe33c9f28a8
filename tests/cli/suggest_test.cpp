// "Did you mean": a mistyped command, long option, style or method gets the closest name in
// the one-line error (exit 2); names are matched without regard to case; nothing close, no
// suggestion.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/run.hpp"
#include "support/synthetic.hpp"

namespace {

namespace fs = std::filesystem;

using scribble::test::Result;

class SuggestTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = scribble::test::temp_dir(); }
  void TearDown() override { fs::remove_all(dir_); }
  Result run(const std::string& args) const { return scribble::test::run_scribble(args, dir_); }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  // One line "scribble: ...", exit 2, containing `hint`; no output file written.
  void expect_hint(const std::string& args, const std::string& hint) const {
    SCOPED_TRACE(args);
    const Result r = run(args);
    scribble::test::expect_one_line_error(r, hint);
    EXPECT_FALSE(fs::exists(path("out.svg")));
  }
  void expect_no_hint(const std::string& args, const std::string& needle) const {
    SCOPED_TRACE(args);
    const Result r = run(args);
    scribble::test::expect_one_line_error(r, needle);
    EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
  }
  std::string dir_;
};

TEST_F(SuggestTest, MistypedCommand) {
  expect_hint("rendr", "did you mean 'render'?");
  expect_hint("rendr -o " + path("out.svg"), "unknown command 'rendr'");
  expect_hint("stiple -n 10 -o " + path("out.svg"), "did you mean 'stipple'?");
  expect_hint("-q conect", "did you mean 'connect'?");
  expect_no_hint("frobnicate", "unknown command 'frobnicate'");
}

TEST_F(SuggestTest, MistypedLongOption) {
  expect_hint("render --pen-widht 0.3", "did you mean '--pen-width'?");
  expect_hint("render --pen-widht 0.3 -o " + path("out.svg"), "unknown option '--pen-widht'");
  expect_hint("render --pen-widht=0.3 -o " + path("out.svg"), "did you mean '--pen-width'?");
  expect_hint("stipple --metod wcvt -o " + path("out.svg"), "did you mean '--method'?");
  // A global flag after the command, and before it.
  expect_hint("render --quite -o " + path("out.svg"), "did you mean '--quiet'?");
  expect_hint("--max-pixls 100 render -o " + path("out.svg"), "did you mean '--max-pixels'?");
  expect_no_hint("render --zebra-stripes -o " + path("out.svg"), "usage");
}

TEST_F(SuggestTest, MistypedStyleAndMethod) {
  expect_hint("render --style voronio -n 50 -o " + path("out.svg"), "did you mean 'voronoi'?");
  expect_hint("render --style voronio -n 50 -o " + path("out.svg"), "scribble: --style: ");
  expect_hint("connect --style delauney -o " + path("out.svg") + " </dev/null",
              "did you mean 'delaunay'?");
  expect_hint("stipple --method smaple -n 10 -o " + path("out.svg"), "did you mean 'sample'?");
  expect_no_hint("render --style sketchy -n 50 -o " + path("out.svg"), "unknown style 'sketchy'");
}

TEST_F(SuggestTest, StyleAndMethodIgnoreCase) {
  for (const std::string style : {"Voronoi", "VORONOI"}) {
    const Result r = run("render --style " + style + " -n 50 -o " + path("out.svg"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("voronoi"), std::string::npos) << r.err;  // the summary names it
    EXPECT_TRUE(fs::exists(path("out.svg")));
    fs::remove(path("out.svg"));
  }
  const Result r = run("stipple --method WCVT -n 20 -o " + path("out.txt"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("wcvt"), std::string::npos) << r.err;
}

}  // namespace
