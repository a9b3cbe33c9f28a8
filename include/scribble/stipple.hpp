// Stippling: place n points whose cells each hold the same ink.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "scribble/density.hpp"
#include "scribble/geometry.hpp"
#include "scribble/progress.hpp"

namespace scribble {

enum class StippleMethod {
  kCccvt,   // capacity-constrained CVT on power diagrams (default)
  kWcvt,    // weighted Lloyd / Secord 2002 (unequal capacities; the baseline)
  kSample,  // density-proportional random placement only (the initialiser of the others)
};

// "cccvt" | "wcvt" | "sample" in any ASCII case; throws OptionError("method", ...) otherwise,
// naming the closest method when there is one (names.hpp).
StippleMethod parse_stipple_method(std::string_view name);
std::string_view stipple_method_name(StippleMethod method);

struct StippleOptions {
  int count = 10000;  // number of points n >= 1
  StippleMethod method = StippleMethod::kCccvt;
  int max_iterations = 20;           // Lloyd (centroid) iterations, >= 0
  double tolerance = 1e-4;           // stop when the mean point move falls below this (pixels) ...
  double capacity_tolerance = 1e-4;  // cccvt: max |cell ink - mean| / mean of the power cells
  // cccvt: at most this many final Newton steps that move the points (minimal-norm steps) until
  // their ordinary Voronoi cells also hold equal ink (max relative error 1e-3); the power
  // weights are then re-solved. 0 = plain CCCVT, whose Voronoi cells are ~5% unequal.
  int balance_passes = 4;
  std::uint64_t seed = 1;
  // Worker threads for the cell integrals (0 = one per core); the points do not depend on it.
  int threads = 0;
  ProgressCallback progress;  // optional; returning false cancels (throws Cancelled)
  // Throws OptionError naming the field (count, max_iterations, ...) when out of range.
  void validate() const;
};

struct StippleResult {
  std::vector<Point> points;     // exactly `count` points, inside [0, W] x [0, H]
  int iterations = 0;            // Lloyd iterations performed
  double capacity_spread = 0.0;  // std/mean of the ink of the final cells (method's own cells)
  double capacity_max = 0.0;     // max/mean of the same
  double voronoi_spread = 0.0;   // std/mean of the ink of the ordinary Voronoi cells
  double voronoi_max = 0.0;      // max/mean of the same
  int newton_steps = 0;          // cccvt: Newton steps (weight solves and balancing)
};

// Places options.count points over the density's W x H frame (pixel units). cccvt: points at
// (after balancing: within a fraction of a pixel of) the centroids of power cells that each
// hold total() / count of ink, to capacity_tolerance; wcvt: points at the centroids of their
// Voronoi cells; sample: the initial placement only. Cell ink is integrated exactly over the
// pixel-constant density. Throws Error("image", "no ink ...") when density.total() == 0 (all
// white), Cancelled when the progress callback says so. Deterministic for a given seed.
// Cost for cccvt: about max_iterations + 10 power diagrams and sparse CG solves of size count
// (10,000 points on 512^2: ~1.1 s CPU; 100,000 on 2048^2: ~21 s).
StippleResult stipple(const DensityMap& density, const StippleOptions& options);

// Equal-ink dots, nominally (no overlaps): n discs of diameter D carry n pi D^2 / 4 of ink.
// The diameter of `count` dots that carry `ink` (pixel^2) ...
double dot_diameter_for_count(double ink, double count);
// ... and the number of dots of diameter `diameter` (pixels) that carry `ink`, at least 1.
int count_for_dot_diameter(double ink, double diameter);

}  // namespace scribble
