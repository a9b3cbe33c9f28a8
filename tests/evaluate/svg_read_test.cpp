// Reading scribble SVGs back: the subset round-trips, anything else is a clear Error.
#include "scribble/svg_read.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <string>

#include "scribble/error.hpp"
#include "scribble/evaluate.hpp"
#include "scribble/write.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

Drawing parse(const std::string& body, const std::string& root = "viewBox=\"0 0 100 50\"") {
  return parse_svg_drawing(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" " + root + ">" + body + "</svg>", "test.svg");
}

void expect_points(const Polyline& line, const std::vector<Point>& want) {
  ASSERT_EQ(line.points.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(line.points[i].x, want[i].x, 1e-12) << i;
    EXPECT_NEAR(line.points[i].y, want[i].y, 1e-12) << i;
  }
}

TEST(SvgRead, ReadsAScribbleFile) {
  const std::string text =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" \"x.dtd\" [ <!ENTITY a \"b\"> ]>\n"
      "<!-- scribble 0.1 -->\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"x\" width=\"25mm\"\n"
      "     height=\"12.5mm\" viewBox=\"0 0 100 50\">\n"
      "  <title>t</title><metadata><x:rdf xmlns:x=\"y\"><path d=\"M0 0L9 9\"/></x:rdf></metadata>\n"
      "  <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "  <g inkscape:groupmode=\"layer\" inkscape:label=\"lines\" fill=\"none\" stroke=\"#000\"\n"
      "     stroke-width=\"0.5\" stroke-linecap=\"round\">\n"
      "    <path d=\"M1 2L3 4 5 6Z M10,10 h5 v5 h-5 z\"/>\n"
      "    <path d='m1.5-2.3.5.5l1e1-1E-1'/>\n"
      "  </g>\n"
      "  <g style=\"display:none\"><path d=\"M0 0L50 50\"/></g>\n"
      "  <g fill=\"black\"><circle cx=\"20\" cy=\"30\" r=\"0.75\"/><circle cx=\"21\" cy=\"31\" "
      "r=\".75\"/></g>\n"
      "</svg>\n";
  const Drawing d = parse_svg_drawing(text, "x.svg");
  EXPECT_DOUBLE_EQ(d.width, 100.0);
  EXPECT_DOUBLE_EQ(d.height, 50.0);
  EXPECT_DOUBLE_EQ(d.line_width, 0.5);
  ASSERT_EQ(d.lines.size(), 3u);
  expect_points(d.lines[0], {{1, 2}, {3, 4}, {5, 6}});
  EXPECT_TRUE(d.lines[0].closed);
  expect_points(d.lines[1], {{10, 10}, {15, 10}, {15, 15}, {10, 15}});
  EXPECT_TRUE(d.lines[1].closed);
  // m is relative, its extra pairs are relative linetos; ".5.5" is two numbers.
  expect_points(d.lines[2], {{1.5, -2.3}, {2.0, -1.8}, {12.0, -1.9}});
  EXPECT_FALSE(d.lines[2].closed);
  ASSERT_EQ(d.dots.size(), 2u);
  EXPECT_DOUBLE_EQ(d.dot_diameter, 1.5);
  EXPECT_DOUBLE_EQ(d.dots[1].x, 21.0);
}

TEST(SvgRead, ToneSpaceIsWrittenAndReadBack) {
  Drawing d;
  d.width = 40;
  d.height = 20;
  d.line_width = 1.0;
  d.lines.push_back({{{1, 1}, {30, 10}}, false});
  for (const ToneSpace space : {ToneSpace::kPixel, ToneSpace::kLinear}) {
    WriteOptions wo;
    wo.tone_space = space;
    const SvgFile f = parse_svg_file(encode_drawing(d, Format::kSvg, wo), "t.svg");
    ASSERT_TRUE(f.tone_space.has_value());
    EXPECT_EQ(*f.tone_space, space);
  }
  EXPECT_FALSE(parse_svg_file(encode_drawing(d, Format::kSvg), "t.svg").tone_space.has_value());
  try {
    parse_svg_file("<svg viewBox=\"0 0 4 4\" data-scribble-tone-space=\"gamma\"></svg>", "t.svg");
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pixel or linear"), std::string::npos) << e.what();
  }
}

// A colour file: each colour its own drawing with its own width; the one-pen reader refuses
// the two widths as before.
TEST(SvgRead, InksGroupTheDrawablesByColour) {
  const std::string text =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 50\">"
      "<g stroke=\"#00A0E0\" stroke-width=\"2\" fill=\"none\"><path d=\"M0 0L10 10\"/>"
      "<path d=\"M5 5L20 5\"/></g>"
      "<g style=\"stroke:#e0007a;stroke-width:0.5\" fill=\"none\"><path d=\"M1 1L2 2\"/></g>"
      "<path d=\"M3 3L4 4\" stroke=\"# 0 0 a 0 e 0\" stroke-width=\"2\"/>"
      "<circle cx=\"7\" cy=\"8\" r=\"1\"/>"
      "</svg>";
  const SvgFile f = parse_svg_inks(text, "c.svg");
  ASSERT_EQ(f.inks.size(), 3u);
  EXPECT_EQ(f.inks[0].paint, "#00a0e0");
  EXPECT_EQ(f.inks[0].drawing.lines.size(), 3u);  // spaces and case do not make a new ink
  EXPECT_DOUBLE_EQ(f.inks[0].drawing.line_width, 2.0);
  EXPECT_EQ(f.inks[1].paint, "#e0007a");
  EXPECT_DOUBLE_EQ(f.inks[1].drawing.line_width, 0.5);
  EXPECT_EQ(f.inks[2].paint, "black");  // a dot's unset fill
  EXPECT_EQ(f.inks[2].drawing.dots.size(), 1u);
  EXPECT_DOUBLE_EQ(f.inks[2].drawing.width, 100.0);
  EXPECT_TRUE(f.drawing.lines.empty() && f.drawing.dots.empty());  // the frame only
  EXPECT_DOUBLE_EQ(f.drawing.width, 100.0);
  EXPECT_THROW(parse_svg_file(text, "c.svg"), Error);  // one pen: widths 2 and 0.5
  std::string many = "<svg viewBox=\"0 0 9 9\">";
  for (int k = 0; k <= kMaxInks; ++k) {
    many += "<path d=\"M0 0L1 1\" stroke=\"#0000" + std::string(k < 16 ? "0" : "") + [](int v) {
      char b[8];
      std::snprintf(b, sizeof b, "%x", v);
      return std::string(b);
    }(k) + "\"/>";
  }
  EXPECT_THROW(parse_svg_inks(many + "</svg>", "m.svg"), Error);
}

TEST(SvgRead, PathCommandsAndImplicitRepeats) {
  const Drawing d = parse(
      "<path stroke-width=\"2\" d=\"M 0 0 10 0 H 20 V 5 v 1 h -1 l 1 1 2 2"
      " Z L 3 3 M5 5 z M 7 7\"/>");
  ASSERT_EQ(d.lines.size(), 3u);
  expect_points(d.lines[0],
                {{0, 0}, {10, 0}, {20, 0}, {20, 5}, {20, 6}, {19, 6}, {20, 7}, {22, 9}});
  EXPECT_TRUE(d.lines[0].closed);
  expect_points(d.lines[1], {{0, 0}, {3, 3}});  // after Z, drawing restarts at the start point
  expect_points(d.lines[2], {{5, 5}, {5, 5}});  // "M p z" is a round-capped dot
  EXPECT_DOUBLE_EQ(d.line_width, 2.0);          // the lone "M 7 7" draws nothing
}

TEST(SvgRead, StyleTransformsAndOtherShapes) {
  const Drawing d = parse(
      "<g transform=\"translate(10 5) scale(2)\" style=\"stroke-width: 0.25px; stroke:black\">"
      "<path d=\"M1 1 L2 1\"/><line x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\"/>"
      "<polyline points=\"0,0 1,0 1,1\"/><polygon points=\"0 0 1 0 1 1\"/>"
      "<circle cx=\"1\" cy=\"1\" r=\"0.5\"/></g>"
      "<path stroke=\"none\" stroke-width=\"9\" d=\"M0 0L1 1\"/>"
      "<defs><path stroke-width=\"9\" d=\"M0 0L1 1\"/></defs>",
      "viewBox=\"10 5 100 50\"");
  EXPECT_DOUBLE_EQ(d.line_width, 0.5);  // scaled by the transform
  ASSERT_EQ(d.lines.size(), 4u);
  expect_points(d.lines[0], {{2, 2}, {4, 2}});  // (10 + 2x - 10, 5 + 2y - 5)
  expect_points(d.lines[1], {{0, 0}, {2, 0}});
  expect_points(d.lines[2], {{0, 0}, {2, 0}, {2, 2}});
  EXPECT_FALSE(d.lines[2].closed);
  EXPECT_TRUE(d.lines[3].closed);
  ASSERT_EQ(d.dots.size(), 1u);
  EXPECT_DOUBLE_EQ(d.dot_diameter, 2.0);
  EXPECT_DOUBLE_EQ(d.dots[0].x, 2.0);

  const Drawing mm = parse("<path stroke-width=\"0.254mm\" d=\"M0 0L1 1\"/>");
  EXPECT_NEAR(mm.line_width, 0.96, 1e-12);
  const Drawing rot = parse("<path transform=\"rotate(90)\" stroke-width=\"3\" d=\"M1 0L2 0\"/>");
  EXPECT_NEAR(rot.lines[0].points[1].y, 2.0, 1e-12);
  EXPECT_NEAR(rot.line_width, 3.0, 1e-12);
  const Drawing plain = parse_svg_drawing("<svg width=\"40\" height=\"30px\"/>", "p.svg");
  EXPECT_DOUBLE_EQ(plain.width, 40.0);
  EXPECT_DOUBLE_EQ(plain.height, 30.0);
  EXPECT_TRUE(plain.lines.empty());
}

TEST(SvgRead, ReadsFilesAndEvaluatesThem) {
  const std::string path = test::temp_dir() + "/stripes.svg";
  {
    std::ofstream out(path);
    out << "<svg viewBox=\"0 0 32 32\"><path stroke-width=\"1\" d=\"";
    for (int y = 2; y < 32; y += 4) out << "M-2 " << y << "H34";
    out << "\"/></svg>";
  }
  const Drawing d = read_svg_drawing(path);
  ASSERT_EQ(d.lines.size(), 8u);
  EvalOptions o;
  o.sigmas = {4.0};
  const ToneReport r = evaluate(d, darkness(test::flat_image(32, 32, 0.25)), o);
  EXPECT_NEAR(r.ink_ratio, 1.0, 0.01);
  EXPECT_LT(r.per_sigma[0].mae, 0.01);
  EXPECT_THROW(read_svg_drawing(path + ".missing"), Error);
  EXPECT_THROW(read_svg_drawing(test::temp_dir()), Error);  // a directory
}

TEST(SvgRead, RejectsMalformedAndUnsupportedInput) {
  const std::string ok = "<svg viewBox=\"0 0 10 10\">";
  const std::vector<std::string> bad = {
      "",
      "hello",
      "<html></html>",
      "<svg>",                                 // no frame
      "<svg viewBox=\"0 0 10\"></svg>",        // 3 numbers
      "<svg viewBox=\"0 0 -1 10\"></svg>",     // negative size
      "<svg viewBox=\"0 0 1e999 10\"></svg>",  // overflow
      "<svg viewBox=\"0 0 nan 10\"></svg>",
      "<svg width=\"10mm\" height=\"10mm\"></svg>",  // no viewBox, not pixels
      ok,                                            // unterminated root
      ok + "<g></svg>",                              // mismatched end tag
      ok + "<path d=\"M0 0L1 1\"></g></svg>",
      ok + "<path d=\"M0 0L1\"/></svg>",  // missing coordinate
      ok + "<path d=\"L1 1\"/></svg>",    // no initial M
      ok + "<path d=\"1 1\"/></svg>",
      ok + "<path d=\"M0 0C1 1 2 2 3 3\"/></svg>",    // curves
      ok + "<path d=\"M0 0A1 1 0 0 1 3 3\"/></svg>",  // arcs
      ok + "<path d=\"M0 0Z 1 1\"/></svg>",           // numbers after Z
      ok + "<path d=\"M0 0L1 1e\"/></svg>",
      ok + "<path d=\"M0 0L1 .\"/></svg>",
      ok + "<path d=\"M0 0L1 inf\"/></svg>",
      ok + "<path d=\"M0 0L1 1e400\"/></svg>",
      ok + "<path d=\"M0 0L1 1\" stroke-width=\"-1\"/></svg>",
      ok + "<path d=\"M0 0L1 1\" stroke-width=\"5%\"/></svg>",
      ok + "<path d=\"M0 0L1 1\" stroke-width=\"1\"/><path d=\"M0 0L1 1\" "
           "stroke-width=\"2\"/></svg>",
      ok + "<g transform=\"scale(1 2)\"><path d=\"M0 0L1 1\"/></g></svg>",
      ok + "<g transform=\"scale(0)\"><path d=\"M0 0L1 1\"/></g></svg>",
      ok + "<g transform=\"skewX(30)\"><path d=\"M0 0L1 1\"/></g></svg>",
      ok + "<g transform=\"translate(1\"><path d=\"M0 0L1 1\"/></g></svg>",
      ok + "<g transform=\"wobble(1)\"></g></svg>",
      ok + "<circle r=\"-1\"/></svg>",
      ok + "<circle r=\"1\"/><circle r=\"2\"/></svg>",
      ok + "<polyline points=\"0 0 1\"/></svg>",
      ok + "<ellipse rx=\"1\" ry=\"2\"/></svg>",
      ok + "<use href=\"#a\"/></svg>",
      ok + "<rect width=\"5\" height=\"5\"/></svg>",  // a black rectangle
      ok + "<style>path{stroke-width:3}</style></svg>",
      ok + "<svg viewBox=\"0 0 1 1\"></svg></svg>",        // nested svg
      ok + "<path d=\"M0 0L1 1\" stroke-width=1/></svg>",  // unquoted
      ok + "<path d=\"M0 0L1 1\"stroke-width=\"1\"/></svg>",
      ok + "<path d=\"M0 0L1 1\" stroke-width/></svg>",
      ok + "<path d=\"M0 0 <L1 1\"/></svg>",
      ok + "<path d=\"M0 0L1 1/></svg>",  // unterminated value
      ok + "<!-- never closed </svg>",
      ok + "<![CDATA[ never closed </svg>",
      ok + "<path",
      ok + "</svg><path d=\"M0 0L1 1\"/>" + "<svg viewBox=\"0 0 1 1\"/>",  // after root: ignored
  };
  for (std::size_t i = 0; i + 1 < bad.size(); ++i) {
    try {
      parse_svg_drawing(bad[i], "bad.svg");
      ADD_FAILURE() << "accepted case " << i << ": " << bad[i];
    } catch (const Error& e) {
      EXPECT_EQ(e.subject(), "bad.svg") << i;
      EXPECT_NE(e.reason().find("line "), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(parse_svg_drawing(bad.back(), "ok.svg"));  // trailing content is not read
}

TEST(SvgRead, DeepNestingAndHugeInputsAreErrors) {
  std::string deep = "<svg viewBox=\"0 0 1 1\">";
  for (int i = 0; i < 300; ++i) deep += "<g>";
  EXPECT_THROW(parse_svg_drawing(deep, "deep.svg"), Error);
  std::string many = "<svg viewBox=\"0 0 1 1\"><path d=\"M0 0";
  many.append(std::size_t{65} << 20, ' ');
  EXPECT_THROW(parse_svg_drawing(many, "big.svg"), Error);
}

// A quick deterministic mutation fuzz: every input either parses or throws scribble::Error.
TEST(SvgRead, MutatedInputNeverEscapesAsAnythingButError) {
  const std::string seed =
      "<?xml version=\"1.0\"?><svg viewBox=\"0 0 64 64\"><g stroke-width=\"0.5\" "
      "transform=\"translate(1,2) rotate(30 4 4)\"><path d=\"M1 2L3 4 5 6Z m1.5-2.3.5.5h4v-3z\"/>"
      "<polyline points=\"1 2 3 4\"/></g><circle cx=\"3\" cy=\"4\" r=\"1\"/><!-- c --></svg>";
  const std::string alphabet = "<>/=\"' MmLlZzHhVv0123456789.-+eE,\n:;gpathdsvc";
  std::mt19937 rng(12345);
  int parsed = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    std::string s = seed;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % (s.size() + 1);
      switch (rng() % 3) {
        case 0:
          if (at < s.size()) s.erase(at, 1 + rng() % 8);
          break;
        case 1:
          s.insert(at, 1, alphabet[rng() % alphabet.size()]);
          break;
        default:
          if (at < s.size()) s[at] = alphabet[rng() % alphabet.size()];
      }
    }
    try {
      const Drawing d = parse_svg_drawing(s, "fuzz.svg");
      EXPECT_GT(d.width, 0.0);
      for (const Polyline& l : d.lines) EXPECT_GE(l.points.size(), 2u);
      ++parsed;
    } catch (const Error&) {
    }
  }
  EXPECT_GT(parsed, 100);  // the mutations do not all break the file
}

}  // namespace
}  // namespace scribble
