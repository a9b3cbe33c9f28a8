// TSPLIB95 reader and writer (G. Reinelt, "TSPLIB95", Universität Heidelberg 1995): symmetric
// TSP files with NODE_COORD_SECTION, and TOUR files. Strict: anything not understood is an
// Error naming the file and line, never a silent guess.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <iterator>
#include <optional>
#include <span>
#include <string>

#include "core/output_file.hpp"
#include "scribble/error.hpp"
#include "scribble/limits.hpp"
#include "scribble/tsp.hpp"
#include "tsp/metric.hpp"

namespace scribble {

namespace {

constexpr std::int64_t kMaxDimension = static_cast<std::int64_t>(limits::kMaxPoints);

// In the order of the enum (edge_weight_name indexes it).
constexpr EdgeWeightInfo kEdgeWeights[] = {
    {EdgeWeightType::euc_2d, "EUC_2D"}, {EdgeWeightType::ceil_2d, "CEIL_2D"},
    {EdgeWeightType::att, "ATT"},       {EdgeWeightType::geo, "GEO"},
    {EdgeWeightType::man_2d, "MAN_2D"}, {EdgeWeightType::max_2d, "MAX_2D"},
};
static_assert([] {
  for (std::size_t i = 0; i < std::size(kEdgeWeights); ++i) {
    if (static_cast<std::size_t>(kEdgeWeights[i].type) != i) return false;
  }
  return true;
}());

// Every distance is at most the L1 span of the coordinates (GEO ones at most half the earth's
// circumference), so n times that bounds any tour: refuse files whose tours could overflow.
void check_length_range(const TsplibProblem& p, const std::string& source) {
  if (p.weight_type == EdgeWeightType::geo || p.points.empty()) return;
  double x0 = p.points[0].x, x1 = x0, y0 = p.points[0].y, y1 = y0;
  for (const Point& q : p.points) {
    x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
    y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  }
  const double bound = ((x1 - x0) + (y1 - y0) + 1.0) * static_cast<double>(p.points.size());
  if (!(bound < 0x1p62)) {
    throw Error(source, "coordinates span too far: tour lengths would overflow 64-bit integers");
  }
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string shorten(std::string_view s) {
  return std::string(s.substr(0, 40)) + (s.size() > 40 ? "..." : "");
}

// Splits text into lines; remembers 1-based line numbers.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (at_ >= text_.size()) return false;
    const std::size_t end = std::min(text_.find('\n', at_), text_.size());
    line = text_.substr(at_, end - at_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    at_ = end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t at_ = 0;
  int number_ = 0;
};

// Whitespace-separated tokens of one line.
std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::optional<std::int64_t> to_int(std::string_view s) {
  std::int64_t v = 0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end) return std::nullopt;
  return v;
}

std::optional<double> to_double(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

struct Keyword {
  std::string key;
  std::string_view value;
};

// "KEY : value", "KEY: value", or a bare "KEY" (section names, EOF).
Keyword keyword(std::string_view line) {
  line = trim(line);
  const std::size_t colon = line.find(':');
  if (colon == std::string_view::npos) {
    const std::size_t space = line.find_first_of(" \t");
    if (space == std::string_view::npos) return {upper(line), {}};
    return {upper(line.substr(0, space)), trim(line.substr(space))};
  }
  return {upper(trim(line.substr(0, colon))), trim(line.substr(colon + 1))};
}

EdgeWeightType weight_type(const std::string& v, const std::string& where) {
  for (const EdgeWeightInfo& info : kEdgeWeights) {
    if (v == info.name) return info.type;
  }
  throw Error(where,
              "EDGE_WEIGHT_TYPE " + shorten(v) + " is not supported (" + edge_weight_list() + ")");
}

std::int64_t dimension_of(std::string_view value, const std::string& where) {
  const auto v = to_int(value);
  if (!v || *v < 1 || *v > kMaxDimension) {
    throw Error(where, "DIMENSION must be an integer in [1, " + std::to_string(kMaxDimension) +
                           "], got '" + shorten(value) + "'");
  }
  return *v;
}

}  // namespace

std::span<const EdgeWeightInfo> edge_weight_types() { return kEdgeWeights; }

std::string_view edge_weight_name(EdgeWeightType type) {
  return kEdgeWeights[static_cast<std::size_t>(type)].name;
}

std::string edge_weight_list() {
  std::string out;
  for (const EdgeWeightInfo& info : kEdgeWeights) {
    if (!out.empty()) out += ", ";
    out += info.name;
  }
  return out;
}

TsplibProblem parse_tsplib(std::string_view text, const std::string& source) {
  TsplibProblem problem;
  Lines lines(text);
  std::string_view line;
  std::int64_t dimension = -1;
  bool have_type = false, have_coords = false;
  auto at = [&](int number) { return "line " + std::to_string(number) + ": "; };
  while (lines.next(line)) {
    if (trim(line).empty()) continue;
    const Keyword kw = keyword(line);
    const int ln = lines.number();
    if (kw.key == "EOF") break;
    if (kw.key == "NAME") {
      problem.name = std::string(kw.value);
    } else if (kw.key == "COMMENT" || kw.key == "DISPLAY_DATA_TYPE") {
    } else if (kw.key == "TYPE") {
      const std::string v = upper(kw.value);
      if (v != "TSP") {
        throw Error(source, at(ln) + "TYPE " + shorten(v) + " is not supported (only TSP)");
      }
    } else if (kw.key == "DIMENSION") {
      dimension = dimension_of(kw.value, source + ": " + at(ln).substr(0, at(ln).size() - 2));
    } else if (kw.key == "EDGE_WEIGHT_TYPE") {
      problem.weight_type = weight_type(upper(kw.value), source + ": line " + std::to_string(ln));
      have_type = true;
    } else if (kw.key == "NODE_COORD_TYPE") {
      if (upper(kw.value) != "TWOD_COORDS") {
        throw Error(source, at(ln) + "NODE_COORD_TYPE " + shorten(kw.value) +
                                " is not supported (only TWOD_COORDS)");
      }
    } else if (kw.key == "NODE_COORD_SECTION") {
      if (dimension < 0) throw Error(source, at(ln) + "NODE_COORD_SECTION before DIMENSION");
      if (have_coords) throw Error(source, at(ln) + "second NODE_COORD_SECTION");
      const auto n = static_cast<std::size_t>(dimension);
      problem.points.assign(n, Point{});
      std::vector<char> seen(n, 0);
      std::size_t count = 0;
      while (count < n) {
        if (!lines.next(line)) {
          throw Error(source, at(lines.number()) + "NODE_COORD_SECTION ends after " +
                                  std::to_string(count) + " of " + std::to_string(n) +
                                  " nodes (truncated file?)");
        }
        const auto tok = tokens(line);
        if (tok.empty()) continue;
        const int nl = lines.number();
        if (tok.size() == 1 && upper(tok[0]) == "EOF") {
          throw Error(source, at(nl) + "EOF after " + std::to_string(count) + " of " +
                                  std::to_string(n) + " nodes (DIMENSION is " + std::to_string(n) +
                                  ")");
        }
        if (tok.size() != 3) {
          throw Error(source, at(nl) + "expected 'node x y', got '" + shorten(trim(line)) + "'");
        }
        const auto id = to_int(tok[0]);
        const auto x = to_double(tok[1]);
        const auto y = to_double(tok[2]);
        if (!id) throw Error(source, at(nl) + "bad node number '" + shorten(tok[0]) + "'");
        if (*id < 1 || *id > dimension) {
          throw Error(source, at(nl) + "node " + std::to_string(*id) + " outside 1.." +
                                  std::to_string(dimension) + " (DIMENSION)");
        }
        if (!x || !y) {
          throw Error(source, at(nl) + "bad coordinate '" + shorten(!x ? tok[1] : tok[2]) + "'");
        }
        const auto i = static_cast<std::size_t>(*id - 1);
        if (seen[i]) throw Error(source, at(nl) + "node " + std::to_string(*id) + " given twice");
        seen[i] = 1;
        problem.points[i] = Point{*x, *y};
        ++count;
      }
      have_coords = true;
    } else if (kw.key.size() > 8 && kw.key.substr(kw.key.size() - 8) == "_SECTION") {
      throw Error(source, at(ln) + kw.key + " is not supported (only NODE_COORD_SECTION)");
    } else {
      // A node line after the section means DIMENSION was too small.
      if (have_coords && to_int(tokens(line)[0])) {
        throw Error(source,
                    at(ln) + "more nodes than DIMENSION (" + std::to_string(dimension) + ")");
      }
      throw Error(source, at(ln) + "unknown keyword '" + shorten(kw.key) + "'");
    }
  }
  if (dimension < 0) throw Error(source, "missing DIMENSION");
  if (!have_type) throw Error(source, "missing EDGE_WEIGHT_TYPE");
  if (!have_coords) throw Error(source, "missing NODE_COORD_SECTION");
  check_length_range(problem, source);
  return problem;
}

TsplibProblem read_tsplib(const std::string& path) {
  TsplibProblem p = parse_tsplib(
      detail::read_input(path, limits::kTsplibFileBytes, detail::Content::kText), path);
  if (p.name.empty()) {
    const std::size_t slash = path.find_last_of('/');
    p.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
    const std::size_t dot = p.name.find_last_of('.');
    if (dot != std::string::npos && dot > 0) p.name.resize(dot);
  }
  return p;
}

std::vector<int> parse_tsplib_tour(std::string_view text, const std::string& source,
                                   std::size_t dimension) {
  Lines lines(text);
  std::string_view line;
  auto at = [&](int number) { return "line " + std::to_string(number) + ": "; };
  while (lines.next(line)) {
    if (trim(line).empty()) continue;
    const Keyword kw = keyword(line);
    const int ln = lines.number();
    if (kw.key == "NAME" || kw.key == "COMMENT") continue;
    if (kw.key == "TYPE") {
      if (upper(kw.value) != "TOUR") {
        throw Error(source, at(ln) + "TYPE " + shorten(kw.value) + " is not TOUR");
      }
      continue;
    }
    if (kw.key == "DIMENSION") {
      const auto dim = dimension_of(kw.value, source + ": line " + std::to_string(ln));
      if (static_cast<std::size_t>(dim) != dimension) {
        throw Error(source, at(ln) + "DIMENSION " + std::to_string(dim) +
                                " does not match the problem's " + std::to_string(dimension));
      }
      continue;
    }
    if (kw.key != "TOUR_SECTION") {
      throw Error(source, at(ln) + "unknown keyword '" + shorten(kw.key) + "'");
    }
    std::vector<int> order;
    std::vector<char> seen(dimension, 0);
    bool ended = false;
    while (!ended && lines.next(line)) {
      for (std::string_view tok : tokens(line)) {
        if (upper(tok) == "EOF" || tok == "-1") {
          ended = true;
          break;
        }
        const auto id = to_int(tok);
        const int nl = lines.number();
        if (!id) throw Error(source, at(nl) + "bad node number '" + shorten(tok) + "'");
        if (*id < 1 || static_cast<std::size_t>(*id) > dimension) {
          throw Error(source, at(nl) + "node " + std::to_string(*id) + " outside 1.." +
                                  std::to_string(dimension));
        }
        if (seen[static_cast<std::size_t>(*id - 1)]++) {
          throw Error(source, at(nl) + "node " + std::to_string(*id) + " visited twice");
        }
        order.push_back(static_cast<int>(*id - 1));
      }
    }
    if (order.size() != dimension) {
      throw Error(source, "TOUR_SECTION has " + std::to_string(order.size()) + " of " +
                              std::to_string(dimension) + " nodes");
    }
    return order;
  }
  throw Error(source, "missing TOUR_SECTION");
}

std::vector<int> read_tsplib_tour(const std::string& path, std::size_t dimension) {
  return parse_tsplib_tour(
      detail::read_input(path, limits::kTsplibFileBytes, detail::Content::kText), path, dimension);
}

std::int64_t tsplib_distance(const TsplibProblem& problem, int i, int j) {
  const int n = static_cast<int>(problem.points.size());
  if (i < 0 || j < 0 || i >= n || j >= n) throw Error("tour", "node index out of range");
  const std::vector<Point> two{problem.points[i], problem.points[j]};
  return static_cast<std::int64_t>(
      detail::Metric(detail::metric_kind(problem.weight_type), two)(0, 1));
}

std::int64_t tour_length(const TsplibProblem& problem, const std::vector<int>& order) {
  const int n = static_cast<int>(problem.points.size());
  for (int c : order) {
    if (c < 0 || c >= n) throw Error("tour", "node index out of range");
  }
  const detail::Metric d(detail::metric_kind(problem.weight_type), problem.points);
  std::int64_t total = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    total += static_cast<std::int64_t>(d(order[i], order[(i + 1) % order.size()]));
  }
  return total;
}

std::string format_tsplib_tour(const std::string& name, const std::vector<int>& order,
                               const std::string& comment) {
  std::string out = "NAME : " + name + "\n";
  if (!comment.empty()) out += "COMMENT : " + comment + "\n";
  out += "TYPE : TOUR\nDIMENSION : " + std::to_string(order.size()) + "\nTOUR_SECTION\n";
  for (int c : order) out += std::to_string(c + 1) + "\n";
  out += "-1\nEOF\n";
  return out;
}

std::string format_tsplib_problem(const TsplibProblem& p, const std::string& comment) {
  std::string out = "NAME : " + p.name + "\n";
  if (!comment.empty()) out += "COMMENT : " + comment + "\n";
  out += "TYPE : TSP\nDIMENSION : " + std::to_string(p.points.size()) +
         "\nEDGE_WEIGHT_TYPE : " + std::string(edge_weight_name(p.weight_type)) +
         "\nNODE_COORD_SECTION\n";
  char line[96];
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    std::snprintf(line, sizeof line, "%zu %.3f %.3f\n", i + 1, p.points[i].x, p.points[i].y);
    out += line;
  }
  return out + "EOF\n";
}

void write_tsplib_problem(const std::string& path, const TsplibProblem& problem,
                          const std::string& comment) {
  detail::write_output(path, format_tsplib_problem(problem, comment));
}

void write_tsplib_tour(const std::string& path, const std::string& name,
                       const std::vector<int>& order, const std::string& comment) {
  detail::write_output(path, format_tsplib_tour(name, order, comment));
}

}  // namespace scribble
