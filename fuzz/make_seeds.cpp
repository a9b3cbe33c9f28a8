// Writes the seed corpora for the fuzz harnesses: fuzz_make_seeds DIR creates DIR/image,
// DIR/points, DIR/tsplib and DIR/svg with small valid inputs of every kind the parsers take.
#include <filesystem>
#include <fstream>
#include <string>

#include "scribble/drawing.hpp"
#include "scribble/write.hpp"
#include "support/encode.hpp"

namespace {

void put(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}
void put(const std::filesystem::path& path, const scribble::test::Bytes& bytes) {
  put(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  namespace fs = std::filesystem;
  using scribble::test::Bytes;
  const fs::path dir = argv[1];
  for (const char* sub : {"image", "points", "tsplib", "svg", "write"}) {
    fs::create_directories(dir / sub);
  }
  Bytes grey(8 * 4);
  for (std::size_t i = 0; i < grey.size(); ++i) grey[i] = static_cast<std::uint8_t>(i * 8);
  using scribble::test::encode_png;
  put(dir / "image/grey8.png", encode_png(8, 4, PNG_COLOR_TYPE_GRAY, 8, grey));
  put(dir / "image/grey16.png", encode_png(4, 2, PNG_COLOR_TYPE_GRAY, 16, grey));
  put(dir / "image/grey1.png", encode_png(8, 2, PNG_COLOR_TYPE_GRAY, 1, {0x5a, 0xa5}));
  put(dir / "image/rgba.png", encode_png(4, 2, PNG_COLOR_TYPE_RGB_ALPHA, 8, grey));
  put(dir / "image/palette.png",
      encode_png(4, 2, PNG_COLOR_TYPE_PALETTE, 8, {0, 1, 2, 0, 1, 2, 0, 1},
                 {{0, 0, 0}, {128, 64, 32}, {255, 255, 255}}, {255, 0}));
  Bytes rgb(8 * 8 * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 5);
  put(dir / "image/rgb.jpg", scribble::test::encode_jpeg(8, 8, 3, rgb));
  put(dir / "image/grey.jpg", scribble::test::encode_jpeg(8, 4, 1, grey));
  put(dir / "image/p1.pbm", "P1\n# bitmap\n4 2\n1 0 1 0\n0 1 0 1\n");
  put(dir / "image/p2.pgm", "P2 3 1 255 0 128 255\n");
  put(dir / "image/p3.ppm", "P3 1 2 65535 1 2 3 65535 0 0\n");
  put(dir / "image/p5.pgm", std::string("P5 2 1 255\n") + char(10) + char(200));
  put(dir / "image/p6.ppm", std::string("P6 1 1 255\n") + "abc");
  put(dir / "image/p5-comment.pgm",
      std::string("P5 2 1 255# after maxval\n") + char(10) + char(200));
  // write: format, option mask, then small numbers (even bytes) or raw doubles (odd bytes).
  put(dir / "write/small.bin", std::string("\x00\x00\x10\x40\x10\x40\x02\x01\x00\x01"
                                           "\x02\x30\x02\x40\x02\x50\x02\x60\x02\x70\x02"
                                           "\x20\x00\x01",
                                           24));
  put(dir / "write/huge.bin",
      std::string("\x03\x07\x01\x00\x00\x00\x00\x00\x00\xf0\x7f\x00\x40\x00\x40\x00"
                  "\x40\x00\x40\x00\x01\x01\x00\x00\x00\x00\x00\x00\x30\x7e\x00\x20",
                  32));
  put(dir / "points/plain.txt", "# x y\n1 2\n3.5 4e1\n-0.5 .25\n");
  put(dir / "points/header.txt", "# scribble points 100 50 1234.5\n10 10\n20 30 # c\n");
  put(dir / "tsplib/euc.tsp",
      "NAME : t\nTYPE : TSP\nDIMENSION : 4\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n"
      "1 0 0\n2 10 0\n3 10 10\n4 0 10\nEOF\n");
  put(dir / "tsplib/geo.tsp",
      "NAME: g\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: GEO\nNODE_COORD_SECTION\n"
      "1 38.24 20.42\n2 39.57 26.15\n3 40.56 25.32\nEOF\n");
  put(dir / "tsplib/att.tsp",
      "NAME: a\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: ATT\nNODE_COORD_SECTION\n1 6734 1453\n2 2233 10\n"
      "3 5530 1424\n");
  put(dir / "tsplib/t.tour",
      "NAME : t.tour\nTYPE : TOUR\nDIMENSION : 4\nTOUR_SECTION\n1\n2\n3\n4\n-1\nEOF\n");
  scribble::Drawing d;
  d.width = 20, d.height = 10, d.line_width = 0.5;
  d.lines.push_back({{{1, 1}, {5, 2}, {9, 8}}, false});
  d.lines.push_back({{{2, 2}, {4, 2}, {4, 4}}, true});
  scribble::write_drawing(d, (dir / "svg/lines.svg").string());
  scribble::Drawing dots;
  dots.width = dots.height = 10, dots.dot_diameter = 1.5;
  dots.dots = {{1, 1}, {5, 5}, {9.5, 2.25}};
  scribble::write_drawing(dots, (dir / "svg/dots.svg").string());
  put(dir / "svg/handwritten.svg",
      "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\"><g stroke-width=\"0.3\">"
      "<path d=\"m1 1h2v2zM5 5l1.5-2.5.5.5\" stroke=\"black\" fill=\"none\"/>"
      "<polyline points=\"1,9 2,8 3,9\" stroke=\"black\"/></g></svg>\n");
  return 0;
}
