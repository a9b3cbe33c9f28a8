// Writers: every number written is a valid number, every option out of range is refused before
// anything is written, the appendix EPS is upright, PDF output is reproducible.
#include "scribble/write.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "output/encode.hpp"
#include "output/number_format.hpp"
#include "scribble/error.hpp"
#include "scribble/gcode.hpp"
#include "scribble/limits.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

constexpr Format kVector[] = {Format::kSvg, Format::kEps, Format::kPdf, Format::kHpgl,
                              Format::kGcode};

Drawing square(double side) {
  Drawing d;
  d.width = side;
  d.height = side;
  d.line_width = side / 100.0;
  d.lines.push_back(
      {{{0.1 * side, 0.1 * side}, {0.9 * side, 0.2 * side}, {0.5 * side, 0.8 * side}}, true});
  d.dots = {{0.5 * side, 0.5 * side}};
  d.dot_diameter = side / 50.0;
  return d;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Write, NumbersAreValidDecimalsAtAnyMagnitude) {
  for (double v : {0.0, -0.0, 1e-9, -1.25, 123456.789, 1e15, -3e59, 1e60, 1e300, -1.7e308}) {
    std::string s;
    detail::append_number(s, v, 3);
    SCOPED_TRACE(s);
    ASSERT_FALSE(s.empty());
    EXPECT_EQ(s.find_first_not_of("-0123456789."), std::string::npos);
    EXPECT_NE(s, "-0");
    const double back = std::strtod(s.c_str(), nullptr);
    EXPECT_LE(std::abs(back - v), std::max(5e-4, 1e-15 * std::abs(v)));
  }
  std::string s;
  EXPECT_THROW(detail::append_number(s, std::numeric_limits<double>::quiet_NaN(), 2), Error);
  EXPECT_THROW(detail::append_number(s, HUGE_VAL, 2), Error);
}

TEST(Write, OptionsOutOfRangeAreRefusedNamingTheField) {
  struct Case {
    const char* field;
    std::function<void(WriteOptions&)> set;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Case> cases = {
      {"width_mm", [](WriteOptions& o) { o.width_mm = 1e300; }},
      {"width_mm", [nan](WriteOptions& o) { o.width_mm = nan; }},
      {"width_mm", [](WriteOptions& o) { o.width_mm = -1.0; }},
      {"gcode.feed", [](WriteOptions& o) { o.gcode.feed = -5.0; }},
      {"gcode.feed", [](WriteOptions& o) { o.gcode.feed = 0.0; }},
      {"gcode.feed", [nan](WriteOptions& o) { o.gcode.feed = nan; }},
      {"gcode.travel_feed", [](WriteOptions& o) { o.gcode.travel_feed = HUGE_VAL; }},
      {"gcode.pen_up", [](WriteOptions& o) { o.gcode.pen_up = "G0 Z2\nM30"; }},
      {"gcode.pen_down", [](WriteOptions& o) { o.gcode.pen_down = "G1\x1b"; }},
      {"gcode.dwell_s", [nan](WriteOptions& o) { o.gcode.dwell_s = nan; }},
      {"gcode.park",
       [](WriteOptions& o) {
         o.gcode.park = Point{1e300, 0};
       }},
      {"pen_name", [](WriteOptions& o) { o.pen_name = "a\"><script>"; }},
      {"layer_split_length", [nan](WriteOptions& o) { o.layer_split_length = nan; }},
      {"bbox", [](WriteOptions& o) { o.bbox[2] = 1e300; }},
  };
  const std::string dir = test::temp_dir();
  for (const Case& c : cases) {
    WriteOptions o;
    c.set(o);
    SCOPED_TRACE(c.field);
    EXPECT_EQ(error_of([&] { o.validate(); }).rfind(std::string(c.field) + ": ", 0), 0u);
    for (Format f : kVector) {
      EXPECT_NE(error_of([&] { write_drawing(square(100), dir + "/out", f, o); }), "");
    }
    EXPECT_NE(access((dir + "/out").c_str(), F_OK), 0) << "a file was written";
  }
}

TEST(Write, NonFiniteDrawingsAreRefusedBeforeWriting) {
  const std::string dir = test::temp_dir();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Drawing> bad(4, square(100));
  bad[0].lines[0].points[1].x = nan;
  bad[1].dots[0].y = HUGE_VAL;
  bad[2].line_width = nan;
  bad[3].width = HUGE_VAL;
  for (const Drawing& d : bad) {
    for (Format f :
         {Format::kSvg, Format::kEps, Format::kPdf, Format::kPng, Format::kHpgl, Format::kGcode}) {
      EXPECT_NE(error_of([&] { write_drawing(d, dir + "/out", f); }), "");
    }
  }
  EXPECT_NE(access((dir + "/out").c_str(), F_OK), 0) << "a file was written";
}

TEST(Write, HpglRefusesCoordinatesBeyondThePlottersRange) {
  Drawing d = square(1.0);
  d.lines[0].points[0].x = 1e9;  // 1e9 units x 1e5 mm x 40 plotter units per mm
  WriteOptions o;
  o.width_mm = 1e5;
  EXPECT_NE(error_of([&] { detail::encode_vector(d, Format::kHpgl, o, "x.hpgl"); }).find("range"),
            std::string::npos);
}

// Every vector format: text formats are printable ASCII lines, and at the largest page size
// every number is still an ordinary decimal.
TEST(Write, LargePagesStillWriteOrdinaryNumbers) {
  WriteOptions o;
  o.width_mm = 1e5;
  for (Format f : {Format::kSvg, Format::kEps, Format::kHpgl, Format::kGcode}) {
    const std::string s = detail::encode_vector(square(512), f, o, "x");
    for (char c : s) {
      ASSERT_TRUE(c == '\n' || (c >= 0x20 && c < 0x7f)) << "byte " << int(c);
    }
    EXPECT_EQ(s.find("inf"), std::string::npos);
    EXPECT_EQ(s.find("nan"), std::string::npos);
  }
}

// G-code: millimetres, y up, the first vertex of the polyline where it should be.
TEST(Write, GcodeCoordinatesAreMillimetresWithYUp) {
  WriteOptions o;
  o.width_mm = 200.0;  // 100 units -> 2 mm per unit
  const std::string g = detail::encode_vector(square(100), Format::kGcode, o, "x.gcode");
  const auto at = g.find("G0 X");
  ASSERT_NE(at, std::string::npos);
  std::istringstream line(g.substr(at + 4));
  double x = 0, y = 0;
  char ychar = 0;
  line >> x >> ychar >> y;
  EXPECT_NEAR(x, 10 * 2.0, 1e-3);
  EXPECT_EQ(ychar, 'Y');
  EXPECT_NEAR(y, (100 - 10) * 2.0, 1e-3);
}

// Dialects by name in any case, a suggestion for a near miss; the time estimate follows the
// feeds and the dwells of the G-code in use.
TEST(Write, GcodeDialectsAndTheirTimeEstimate) {
  EXPECT_EQ(gcode_dialect("GRBL-Servo").pen_up, "M5");
  EXPECT_TRUE(gcode_dialect("marlin").feed_on_travel);
  EXPECT_FALSE(gcode_dialect("grbl-z").feed_on_travel);
  EXPECT_NE(error_of([] { gcode_dialect("marlni"); }).find("did you mean 'marlin'"),
            std::string::npos);
  GcodeOptions g = gcode_dialect("grbl-servo");
  g.feed = 600.0;
  g.travel_feed = 6000.0;
  PlotSpeeds base;
  base.seconds_per_lift = 0.1;
  const PlotSpeeds s = gcode_speeds(g, base);
  EXPECT_DOUBLE_EQ(s.draw_mm_per_s, 10.0);
  EXPECT_DOUBLE_EQ(s.travel_mm_per_s, 100.0);
  EXPECT_DOUBLE_EQ(s.seconds_per_lift, 0.1 + 2 * 0.15);
  PlotStats st;
  st.drawn_length = 1000, st.travel_length = 500, st.strokes = 10;
  EXPECT_DOUBLE_EQ(plot_seconds(st, s), 100.0 + 5.0 + 10 * 0.4);
}

// Origin corners and mirroring move the same point to where the machine expects it.
TEST(Write, GcodeOriginAndMirror) {
  Drawing d;
  d.width = 100, d.height = 50;
  d.lines.push_back(Polyline{{{10, 5}, {20, 5}}, false});
  auto first_move = [&](const WriteOptions& o) {
    const std::string g = detail::encode_vector(d, Format::kGcode, o, "x.gcode");
    double x = -1, y = -1;
    std::sscanf(g.c_str() + g.find("G0 X"), "G0 X%lf Y%lf", &x, &y);
    return Point{x, y};
  };
  WriteOptions o;
  o.width_mm = 100.0;  // 1 mm per unit, a 100 x 50 mm page
  const Point bl = first_move(o);
  EXPECT_NEAR(bl.x, 10, 1e-9);
  EXPECT_NEAR(bl.y, 45, 1e-9);
  o.gcode.origin = Corner::kTopLeft;
  EXPECT_NEAR(first_move(o).y, 5, 1e-9);
  o.gcode.origin = Corner::kTopRight;
  EXPECT_NEAR(first_move(o).x, 90, 1e-9);
  o.gcode.mirror_x = true;  // flipped on the page, then measured from the right
  EXPECT_NEAR(first_move(o).x, 10, 1e-9);
}

// HPGL: 40 plotter units per mm, y up; one PU (pen up) move to each stroke's start, then PD
// through its vertices, back to the start for a closed stroke.
TEST(Write, HpglCoordinatesArePlotterUnitsWithYUp) {
  WriteOptions o;
  o.width_mm = 200.0;  // 100 units -> 2 mm per unit -> 80 plotter units per unit
  const Drawing d = square(100);
  const std::string h = detail::encode_vector(d, Format::kHpgl, o, "x.hpgl");
  const auto pu = h.find("PU");
  ASSERT_NE(pu, std::string::npos);
  std::vector<long> v;
  for (std::size_t at = pu + 2; at < h.size() && h[at] != '\n';) {
    char* end = nullptr;
    const long n = std::strtol(h.c_str() + at, &end, 10);
    if (end == h.c_str() + at) {
      ++at;
      continue;
    }
    v.push_back(n);
    at = static_cast<std::size_t>(end - h.c_str());
  }
  const auto& p = d.lines[0].points;
  ASSERT_EQ(v.size(), 2 * (p.size() + 1));  // PU start; PD the rest and back to the start
  for (std::size_t i = 0; i <= p.size(); ++i) {
    const Point& q = p[i % p.size()];
    const std::size_t k = 2 * i;
    EXPECT_EQ(v[k], std::lround(q.x * 80.0)) << i;
    EXPECT_EQ(v[k + 1], std::lround((100 - q.y) * 80.0)) << i;
  }
}

// The paper's appendix EPS (--bbox): drawing units, y down like the point files; the picture
// must come out upright, so a point near the top of the image lands near the top of the box.
TEST(Write, AppendixEpsIsUpright) {
  Drawing d;
  d.width = 512, d.height = 512;
  d.line_width = 0.0;
  d.lines.push_back({{{100, 20}, {400, 30}}, false});  // near the top of the image (y down)
  WriteOptions o;
  o.bbox[0] = 0, o.bbox[1] = 0, o.bbox[2] = 512, o.bbox[3] = 512;
  const std::string eps = detail::encode_vector(d, Format::kEps, o, "x.eps");
  // "tx ty translate s dup neg scale": device y = ty - s * y.
  const auto at = eps.find(" translate ");
  ASSERT_NE(at, std::string::npos);
  const auto line_start = eps.rfind('\n', at) + 1;
  std::istringstream header(eps.substr(line_start));
  double tx = 0, ty = 0, s = 0;
  std::string word;
  header >> tx >> ty >> word >> s;
  ASSERT_EQ(word, "translate");
  EXPECT_GT(ty - s * 20.0, 400.0);
  EXPECT_LE(ty - s * 20.0, 512.0);
}

TEST(Write, PdfIsTheSameBytesEveryTime) {
  const std::string a = detail::encode_vector(square(300), Format::kPdf, {}, "a.pdf");
  sleep(1);  // a creation date would now differ
  const std::string b = detail::encode_vector(square(300), Format::kPdf, {}, "b.pdf");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.find("CreationDate"), std::string::npos);
}

TEST(Write, FormatsByExtensionAndByName) {
  EXPECT_EQ(format_for_path("a/b.SVG"), Format::kSvg);
  EXPECT_EQ(format_for_path("x.nc"), Format::kGcode);
  EXPECT_EQ(format_for_extension("Eps", "--format"), Format::kEps);
  EXPECT_EQ(error_of([] { format_for_extension("docx", "--format"); }).rfind("--format: ", 0), 0u);
  EXPECT_EQ(error_of([] { format_for_path("dir.svg/noext"); }).rfind("dir.svg/noext: ", 0), 0u);
}

TEST(Write, EncodeDrawingIsTheBytesWriteDrawingWrites) {
  const Drawing d = square(100.0);
  const std::string path = ::testing::TempDir() + "encode_drawing.svg";
  write_drawing(d, path);
  std::ifstream in(path);
  std::stringstream file;
  file << in.rdbuf();
  EXPECT_EQ(encode_drawing(d, Format::kSvg), file.str());
  std::remove(path.c_str());
  EXPECT_EQ(error_of([&] { encode_drawing(d, Format::kPng); }).rfind("png: ", 0), 0u);
}

TEST(Write, PlotWriteOptionsCarryThePlotsScaleAndPlacement) {
  PlotResult r;
  r.mm_per_unit = 1.0;  // on a page
  r.width_mm = 210.0;
  r.placement = Placement{512, 512, 0.37, 10, 20, 0};
  WriteOptions base;
  base.layer_split_length = 1000.0;  // mm
  WriteOptions o = plot_write_options(r, base);
  EXPECT_EQ(o.width_mm, 210.0);
  EXPECT_EQ(o.layer_split_length, 1000.0);
  ASSERT_TRUE(o.placement.has_value());
  EXPECT_NEAR(o.png_scale, 150.0 / 25.4, 1e-12);  // a page preview is 150 dpi
  r.placement.reset();
  r.mm_per_unit = 0.25;  // no page: 0.25 mm per pixel
  o = plot_write_options(r, base, 0.0);
  EXPECT_EQ(o.layer_split_length, 4000.0);
  EXPECT_EQ(o.png_scale, 1.0);  // one pixel per drawing unit
  EXPECT_NEAR(plot_write_options(r, base, 300.0).png_scale, 300.0 / 25.4 * 0.25, 1e-12);
  EXPECT_EQ(error_of([&] { plot_write_options(r, base, 1.0); }).rfind("dpi: ", 0), 0u);
  // check_dpi: 0 is only plot_write_options' "default", not a resolution.
  EXPECT_NO_THROW(check_dpi(limits::kMinDpi));
  EXPECT_NO_THROW(check_dpi(limits::kMaxDpi));
  EXPECT_EQ(error_of([] { check_dpi(0.0); }).rfind("dpi: ", 0), 0u);
  EXPECT_EQ(error_of([] { check_dpi(limits::kMaxDpi + 1); }).rfind("dpi: ", 0), 0u);
}

TEST(Write, GcodeAndSvgSettingsAsUsersWriteThem) {
  EXPECT_EQ(parse_corner("top-right"), Corner::kTopRight);
  EXPECT_EQ(error_of([] { parse_corner("north"); }).rfind("gcode.origin: ", 0), 0u);
  GcodeOptions g;
  parse_mirror("xy", g);
  EXPECT_TRUE(g.mirror_x && g.mirror_y);
  parse_mirror("none", g);
  EXPECT_FALSE(g.mirror_x || g.mirror_y);
  EXPECT_EQ(error_of([&] { parse_mirror("z", g); }).rfind("gcode.mirror: ", 0), 0u);
  const Point p = parse_park("-1cm,20");
  EXPECT_DOUBLE_EQ(p.x, -10.0);
  EXPECT_DOUBLE_EQ(p.y, 20.0);
  EXPECT_EQ(error_of([] { parse_park("10"); }).rfind("gcode.park: ", 0), 0u);
  EXPECT_EQ(parse_svg_unit("px"), LengthUnit::kPx);
  EXPECT_EQ(error_of([] { parse_svg_unit("m"); }).rfind("svg_unit: ", 0), 0u);
}

}  // namespace
}  // namespace scribble
