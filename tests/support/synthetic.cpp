#include "support/synthetic.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

namespace scribble::test {

Image ramp_image(int width, int height, double d0, double d1) {
  Image img;
  img.width = width;
  img.height = height;
  img.grey.resize(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double t = width > 1 ? (x + 0.5) / width : 0.5;
      img.grey[static_cast<std::size_t>(y) * width + x] =
          static_cast<float>(grey_of_darkness(d0 + (d1 - d0) * t, kDefaultToneSpace));
    }
  }
  return img;
}

Image flat_image(int width, int height, double darkness) {
  return ramp_image(width, height, darkness, darkness);
}

DensityMap density_of(const Image& image) { return darkness(image); }

std::vector<Point> random_points(int n, unsigned seed, double width, double height) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, width), uy(0.0, height < 0 ? width : height);
  std::vector<Point> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = {ux(rng), uy(rng)};
  return p;
}

std::vector<Point> clustered_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  std::normal_distribution<double> g(0.0, 15.0);
  std::vector<Point> centres(8);
  for (auto& c : centres) c = {u(rng), u(rng)};
  std::vector<Point> p(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point& c = centres[i % centres.size()];
    p[i] = {c.x + g(rng), c.y + g(rng)};
  }
  return p;
}

int proper_crossings(const std::vector<Point>& p, const std::vector<int>& order) {
  auto orient = [](const Point& a, const Point& b, const Point& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  const std::size_t n = order.size();
  int count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = p[order[i]];
    const Point& b = p[order[(i + 1) % n]];
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      const Point& c = p[order[j]];
      const Point& d = p[order[(j + 1) % n]];
      if (std::max(c.x, d.x) < std::min(a.x, b.x) || std::max(a.x, b.x) < std::min(c.x, d.x)) {
        continue;
      }
      if (orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0) ++count;
    }
  }
  return count;
}

std::string data_path(const std::string& relative) {
  return std::string(SCRIBBLE_SOURCE_DIR) + "/data/" + relative;
}

std::string shared_path(const std::string& relative) {
  const std::string path = std::string(SCRIBBLE_SOURCE_DIR) + "/../shared/" + relative;
  return ::access(path.c_str(), R_OK) == 0 ? path : std::string();
}

GridInstance grid_instance(int rows, int cols, int spacing, double degrees) {
  if ((rows * cols) % 2 != 0 || rows < 2 || cols < 2) {
    throw std::invalid_argument("grid_instance: rows * cols must be even, both >= 2");
  }
  const double a = degrees * std::numbers::pi / 180.0;
  GridInstance g;
  std::ostringstream tsp;
  tsp << "NAME : grid" << rows << "x" << cols << "\nTYPE : TSP\nDIMENSION : " << rows * cols
      << "\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n";
  tsp.precision(17);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = c * spacing, y = r * spacing;
      tsp << r * cols + c + 1 << ' ' << x * std::cos(a) - y * std::sin(a) + 1e5 << ' '
          << x * std::sin(a) + y * std::cos(a) + 1e5 << '\n';
    }
  }
  tsp << "EOF\n";
  g.tsplib = tsp.str();
  // Boustrophedon over columns 1.. with column 0 as the way back (rows even), or the same
  // transposed (cols even).
  std::vector<int> order;
  const bool by_rows = rows % 2 == 0;
  const int outer = by_rows ? rows : cols, inner = by_rows ? cols : rows;
  auto node = [&](int o, int i) { return by_rows ? o * cols + i : i * cols + o; };
  for (int o = 0; o < outer; ++o) {
    for (int k = 1; k < inner; ++k) order.push_back(node(o, o % 2 == 0 ? k : inner - k));
  }
  for (int o = outer - 1; o >= 0; --o) order.push_back(node(o, 0));
  std::ostringstream tour;
  tour << "NAME : grid.tour\nTYPE : TOUR\nDIMENSION : " << rows * cols << "\nTOUR_SECTION\n";
  for (int v : order) tour << v + 1 << '\n';
  tour << "-1\nEOF\n";
  g.tour = tour.str();
  g.optimum = static_cast<long>(rows) * cols * spacing;
  return g;
}

std::string temp_dir() {
  const char* base = std::getenv("TMPDIR");
  std::string tmpl = std::string(base ? base : "/tmp") + "/scribble-test-XXXXXX";
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  return tmpl;
}

}  // namespace scribble::test
