// Point files: "x y" per line, '#' comments, optional "# scribble points W H INK" header.
#include "scribble/points.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

#include "core/output_file.hpp"
#include "scribble/error.hpp"
#include "scribble/limits.hpp"

namespace scribble {
namespace {

using limits::kMaxCoordinate;
using limits::kMaxPoints;

// Decimal notation only: from_chars also takes "inf", "nan" and hex, which are refused.
bool parse_double(std::string_view token, double& out) {
  if (token.empty() || token.find_first_not_of("0123456789+-.eE") != std::string_view::npos) {
    return false;
  }
  if (token[0] == '+') token.remove_prefix(1);  // from_chars takes no '+'
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
  return ec == std::errc() && end == token.data() + token.size();
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// The next whitespace-separated token of `rest` ("" at the end), removed from it.
std::string_view next_token(std::string_view& rest) {
  std::size_t i = 0;
  while (i < rest.size() && is_space(rest[i])) ++i;
  std::size_t j = i;
  while (j < rest.size() && !is_space(rest[j])) ++j;
  const std::string_view token = rest.substr(i, j - i);
  rest.remove_prefix(j);
  return token;
}

// One line at a time, so a file read in chunks is checked as it arrives.
class PointParser {
 public:
  explicit PointParser(std::string name) : name_(std::move(name)) {}

  void line(std::string_view text) {
    ++line_no_;
    std::string_view rest = text;
    const std::string_view sx = next_token(rest);
    if (sx.empty()) return;
    if (sx[0] == '#') return header(std::string(text.substr(text.find('#') + 1)));
    const std::string_view sy = next_token(rest);
    const std::string_view extra = next_token(rest);
    Point p;
    auto where = [this] { return "line " + std::to_string(line_no_) + ": "; };
    if (sy.empty() || sy[0] == '#') throw Error(name_, where() + "expected two numbers \"x y\"");
    if (!extra.empty() && extra[0] != '#') throw Error(name_, where() + "more than two numbers");
    if (!parse_double(sx, p.x) || !parse_double(sy, p.y)) {
      throw Error(name_, where() + "not a number");
    }
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > kMaxCoordinate ||
        std::abs(p.y) > kMaxCoordinate) {
      throw Error(name_, where() + "coordinate is not finite or out of range (|x|, |y| <= 1e9)");
    }
    if (set_.points.size() >= kMaxPoints) {
      throw Error(name_, "more than " + std::to_string(kMaxPoints) + " points");
    }
    set_.points.push_back(p);
  }
  PointSet take() { return std::move(set_); }

 private:
  void header(const std::string& text) {
    std::istringstream header(text);
    std::string word1, word2;
    double w = 0, h = 0, ink = 0;
    if (header >> word1 >> word2 && word1 == "scribble" && word2 == "points" &&
        header >> w >> h >> ink && std::isfinite(w) && std::isfinite(h) && w > 0 && h > 0 &&
        std::isfinite(ink) && ink >= 0) {
      set_.width = w;
      set_.height = h;
      set_.image_ink = ink;
    }
  }

  const std::string name_;
  PointSet set_;
  std::size_t line_no_ = 0;
};

}  // namespace

PointSet read_points(std::istream& in, const std::string& name) {
  PointParser parser(name);
  std::string line;
  while (std::getline(in, line)) parser.line(line);
  if (in.bad()) throw Error(name, "read error");
  return parser.take();
}

PointSet read_points_file(const std::string& path) {
  PointParser parser(path == "-" ? std::string("stdin") : path);
  detail::read_text_lines(path, limits::kPointFileBytes,
                          [&parser](std::string_view line) { parser.line(line); });
  return parser.take();
}

void write_points_file(const PointSet& set, const std::string& path) {
  std::ostringstream out;
  out.precision(10);
  out << "# scribble points " << set.width << ' ' << set.height << ' ' << set.image_ink << '\n';
  out << "# x y in pixel units of a " << set.width << "x" << set.height
      << " image, origin top-left, y down\n";
  out.precision(6);
  out << std::fixed;
  for (const Point& p : set.points) out << p.x << ' ' << p.y << '\n';
  detail::write_output(path, out.str());
}

}  // namespace scribble
