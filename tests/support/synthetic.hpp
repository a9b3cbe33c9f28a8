// Synthetic inputs for tests: images and density maps with known answers.
#pragma once

#include <string>
#include <vector>

#include "scribble/density.hpp"
#include "scribble/geometry.hpp"
#include "scribble/image.hpp"

namespace scribble::test {

// Horizontal ramp: darkness (in the default tone space: darkness(image) gives it back) rises
// linearly from `d0` at the left to `d1` at the right.
Image ramp_image(int width, int height, double d0 = 0.0, double d1 = 1.0);
// Flat image of one darkness.
Image flat_image(int width, int height, double darkness);
DensityMap density_of(const Image& image);

// n uniform random points in [0, width) x [0, height) (height < 0: square).
std::vector<Point> random_points(int n, unsigned seed, double width = 1000.0, double height = -1.0);
// n points in 8 Gaussian clusters (sigma 15) centred uniformly in [0, 1000)^2.
std::vector<Point> clustered_points(int n, unsigned seed);

// Pairs of edges of the closed tour `order` through `points` that cross at a point interior
// to both (brute force, O(n^2)).
int proper_crossings(const std::vector<Point>& points, const std::vector<int>& order);

// Path of a file the project ships in data/ (always present, also in a bare clone).
std::string data_path(const std::string& relative);
// Path of an optional extra resource in ../shared beside the source tree, or "" when it is
// absent (a bare clone): tests that use one skip with SCRIBBLE_SKIP_WITHOUT_SHARED.
std::string shared_path(const std::string& relative);
#define SCRIBBLE_SKIP_WITHOUT_SHARED(path) \
  if ((path).empty()) GTEST_SKIP() << "extra check: ../shared is not beside the source tree"

// A TSPLIB EUC_2D instance of a rows x cols square grid of `spacing`, rotated by `degrees`, with
// its optimum: rows * cols * spacing (every edge is >= spacing; rows * cols must be even, so a
// tour of grid edges exists). `spacing` an integer >= 10 keeps grid edges exact under nint.
struct GridInstance {
  std::string tsplib;  // the .tsp text
  std::string tour;    // an optimal tour in .tour format
  long optimum = 0;
};
GridInstance grid_instance(int rows, int cols, int spacing, double degrees);
// A fresh, empty temporary directory (removed at process exit is not guaranteed).
std::string temp_dir();

}  // namespace scribble::test
