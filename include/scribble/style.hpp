// The drawing styles, described in one table that everything iterates: the command line
// (names, help), the pipeline (which family draws a style, the tone law calibration and the
// pen solve use), the tests and the benches. Adding a style: docs/pipeline.md, "Adding a style".
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace scribble {

enum class Style {
  kStipples,     // dots
  kTsp,          // one closed tour through all points (TSP Art)
  kMst,          // Euclidean minimum spanning tree
  kDelaunay,     // Delaunay triangulation edges ("structure")
  kVoronoi,      // Voronoi edges: circumcentres of adjacent triangles ("pavement")
  kCubes,        // each triangle's circumcentre to its three vertices
  kOrganic,      // centroids of adjacent triangles joined
  kCubesEven,    // each triangle's centroid to its three vertices
  kRdEdges,      // recursive division: every cut and the frame
  kRdTree,       // recursive division: a spanning tree of the leaves
  kRdMaze,       // recursive division: the cuts with one door each, a perfect maze
  kRdLoop,       // recursive division: one closed curve around the tree
  kRdLoopRound,  // the same with rounded corners
};

// What draws a style.
enum class StyleFamily {
  kDots,             // the stipples themselves, as discs
  kPointGraph,       // lines connecting the stipples (connect())
  kDensityDivision,  // recursive division of the density into equal-ink rectangles (rd.hpp)
};

struct StyleInfo {
  Style style;
  std::string_view name;  // as on the command line
  StyleFamily family;
  // The tone law: ink laid down grows as (point density)^ink_exponent — 1 for dots, 1/2 for
  // lines (Ahmed 2015, eq. 5; rectangle perimeters too). Calibration raises its density
  // corrections to 1 / ink_exponent; the pen-width solve starts from coverage ~ n^ink_exponent.
  double ink_exponent;
  bool one_stroke;  // the whole drawing is one closed stroke
  bool preprocess;  // the paper's pre-processing is on by default (line styles)
  // render() stipples with the Voronoi balance (StippleOptions::balance_passes), which makes
  // the ordinary Voronoi cells hold equal ink at a small cost in regularity. Off for tsp and
  // mst: without it their tone is closer (camera, 5,000 points, 2 calibration passes: tsp
  // MAE(2h) 0.0120 -> 0.0079; docs/pipeline.md, "Kicks by count, Voronoi balance by style").
  // Off for the rd styles, which do not stipple.
  bool voronoi_balance;
};

// Every style, in the order of the enum.
std::span<const StyleInfo> styles();
const StyleInfo& style_info(Style style);

// Style names as on the command line. parse_style ignores ASCII case ("Voronoi") and throws
// OptionError("style", ...) for unknown names, with the closest name (names.hpp) and the list.
Style parse_style(std::string_view name);
std::string_view style_name(Style style);
std::string style_list();  // "stipples, tsp, mst, ..." for help texts

}  // namespace scribble
