// Power cells clipped to the image, and exact integrals of a pixel-constant density over them.
#pragma once

#include <span>
#include <vector>

#include "scribble/density.hpp"
#include "scribble/geometry.hpp"
#include "stipple/power_diagram.hpp"

namespace scribble::detail {

// Integrals of rho over one cell: mass, first moments, and its area.
struct CellSums {
  double mass = 0.0;
  double mx = 0.0;  // integral of x rho
  double my = 0.0;  // integral of y rho
  double area = 0.0;
};

// A shared edge of two power cells i < j with the Newton coupling
// integral_{edge} rho ds / (2 |x_i - x_j|) = -d mass_i / d w_j.
struct CellCoupling {
  int i = 0;
  int j = 0;
  double value = 0.0;
  double line = 0.0;      // integral of rho along the edge
  Point moment;           // integral of x rho along the edge (both coordinates)
  double distance = 0.0;  // |x_i - x_j|
};

// Integrals of rho along one edge.
struct LineSums {
  double mass = 0.0;
  double mx = 0.0;
  double my = 0.0;
};

struct CellEvaluation {
  Adjacency adjacency;
  std::vector<CellSums> cells;          // one per site; all zero for an empty (hidden) cell
  std::vector<CellCoupling> couplings;  // only when asked for
};

// The density rho + floor, with floor >= 0 added to every pixel (it keeps every non-empty cell's
// mass positive in white areas). Integrates over polygons exactly, by Green's theorem on the
// row prefix sums: mass = contour integral of F dy with F(x, y) = integral_0^x rho(t, y) dt,
// which is linear in x inside a pixel, so each edge piece between pixel boundaries is
// integrated in closed form. Cost O(pixel boundaries the contour crosses), not O(area).
class CellIntegrator {
 public:
  // `threads` (>= 1) evaluate the cells; the sums do not depend on it.
  CellIntegrator(const DensityMap& density, double floor, int threads = 1);

  int width() const { return width_; }
  int height() const { return height_; }
  double floor() const { return floor_; }
  double total() const { return total_; }  // integral of rho + floor over the image
  int threads() const { return threads_; }

  // Adds the contour contribution of the directed edge a -> b to `sums` (mass and moments,
  // for a polygon whose signed area  contour integral of x dy  is positive), and, when `line`
  // is not null, the integrals of rho + floor and of x (rho + floor) along the edge (ds).
  void add_edge(Point a, Point b, CellSums& sums, LineSums* line) const;

 private:
  const DensityMap& density_;
  int width_ = 0;
  int height_ = 0;
  double floor_ = 0.0;
  double total_ = 0.0;
  int threads_ = 1;
};

// Reusable buffers of clip_cell.
struct ClipScratch {
  std::vector<Point> polygon;
  std::vector<int> labels;
  std::vector<double> value;
};

// Clips the image rectangle [0, W] x [0, H] by the power half-planes of site i against its
// neighbours. On return `polygon` holds the cell's vertices (positive orientation) and
// `labels[k]` the neighbour whose bisector carries edge polygon[k] -> polygon[k + 1]
// (-1 for the image border). Empty when the cell misses the image.
void clip_cell(int i, const std::vector<Point>& sites, const std::vector<double>& weights,
               const Adjacency& adjacency, double width, double height, std::vector<Point>& polygon,
               std::vector<int>& labels, ClipScratch& scratch);
// The same against the given neighbours of a visible site i.
void clip_cell(int i, const std::vector<Point>& sites, const std::vector<double>& weights,
               std::span<const int> neighbours, double width, double height,
               std::vector<Point>& polygon, std::vector<int>& labels, ClipScratch& scratch);

// Power cells of all sites with their sums (and couplings when `couplings`).
// Every site must lie in the image rectangle.
void evaluate_cells(const CellIntegrator& integrator, const std::vector<Point>& sites,
                    const std::vector<double>& weights, bool couplings, CellEvaluation& out);

}  // namespace scribble::detail
