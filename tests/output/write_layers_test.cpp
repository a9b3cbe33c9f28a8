// Several pens in one file: SVG layers carry their pens' colours and the multiply blend, HPGL
// and G-code change pen per layer, PNG previews composite with the multiply model, and what
// cannot be written is refused before anything is.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "scribble/error.hpp"
#include "scribble/image.hpp"
#include "scribble/write.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

// Two overlapping pens over a 100 x 100 frame: a cyan line, a yellow line and yellow dots.
std::vector<InkLayer> two_pens() {
  const std::vector<Pen> pens = parse_pens("cyan,yellow");
  Drawing cyan;
  cyan.width = cyan.height = 100;
  cyan.line_width = 20;
  cyan.lines.push_back({{{10, 50}, {90, 50}}, false});
  Drawing yellow = cyan;
  yellow.lines = {{{{50, 10}, {50, 90}}, false}};
  yellow.dots = {{20, 20}, {80, 80}};
  yellow.dot_diameter = 6;
  return {{cyan, pens[0]}, {yellow, pens[1]}};
}

std::size_t count(const std::string& s, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = s.find(needle); at != std::string::npos; at = s.find(needle, at + 1)) ++n;
  return n;
}

TEST(WriteLayers, SvgHasANumberedLayerPerPenInItsColour) {
  const std::string svg = encode_layers(two_pens(), Format::kSvg);
  EXPECT_NE(svg.find("inkscape:label=\"1 cyan\""), std::string::npos);
  EXPECT_NE(svg.find("inkscape:label=\"2 yellow\""), std::string::npos);
  EXPECT_NE(svg.find("inkscape:label=\"3 yellow dots\""), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"#00a0e0\""), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"#ffe600\""), std::string::npos);
  EXPECT_NE(svg.find("fill=\"#ffe600\""), std::string::npos);
  EXPECT_EQ(count(svg, "mix-blend-mode:multiply"), 3u);
}

TEST(WriteLayers, PlotterFormatsChangePenPerLayer) {
  const std::string hpgl = encode_layers(two_pens(), Format::kHpgl);
  EXPECT_NE(hpgl.find("SP1;"), std::string::npos);
  EXPECT_NE(hpgl.find("SP2;"), std::string::npos);
  EXPECT_EQ(hpgl.find("SP3;"), std::string::npos);
  const std::string gcode = encode_layers(two_pens(), Format::kGcode);
  EXPECT_EQ(count(gcode, "M0\n"), 1u);  // one change: cyan, then yellow
  // The yellow dots are drawn as taps in yellow's layer: after the pen change.
  EXPECT_GT(count(gcode.substr(gcode.find("M0\n")), "G1 Z0"), 2u);
}

TEST(WriteLayers, PngCompositeMultipliesTheInks) {
  const std::string path = test::temp_dir() + "/two.png";
  write_layers(two_pens(), path, Format::kPng);
  LoadOptions lo;
  lo.keep_colour = true;
  const Image img = load_image(path, lo);
  ASSERT_EQ(img.width, 100);
  auto rgb = [&](int x, int y) { return pixel_colour(img, static_cast<std::size_t>(y) * 100 + x); };
  const Rgb paper = rgb(5, 95), cyan = rgb(20, 50), yellow = rgb(50, 20), both = rgb(50, 50);
  EXPECT_GT(paper.r, 0.99);
  EXPECT_NEAR(cyan.r, 0.0, 0.02);
  EXPECT_NEAR(cyan.g, 0xa0 / 255.0, 0.02);
  EXPECT_NEAR(yellow.b, 0.0, 0.02);
  // Overprint: cyan x yellow per linear channel, a green.
  EXPECT_NEAR(srgb_to_linear(both.g), srgb_to_linear(0xa0 / 255.0) * srgb_to_linear(0xe6 / 255.0),
              0.02);
  EXPECT_LT(both.r, 0.05);
  EXPECT_LT(both.b, 0.1);
}

TEST(WriteLayers, PdfIsWrittenAndTheUnwritableIsRefused) {
  const std::string pdf = encode_layers(two_pens(), Format::kPdf);
  EXPECT_EQ(pdf.rfind("%PDF", 0), 0u);
  EXPECT_NE(pdf.find("/Multiply"), std::string::npos);
  EXPECT_THROW(encode_layers(two_pens(), Format::kEps), Error);
  EXPECT_THROW(encode_layers({}, Format::kSvg), Error);
  std::vector<InkLayer> mismatched = two_pens();
  mismatched[1].drawing.width = 50;
  EXPECT_THROW(encode_layers(mismatched, Format::kSvg), Error);
  const std::string path = test::temp_dir() + "/never.svg";
  EXPECT_THROW(write_layers(mismatched, path, Format::kSvg), Error);
  EXPECT_FALSE(std::ifstream(path).good());
}

}  // namespace
}  // namespace scribble
