// The style table: one row per style, in the order of the enum (checked at compile time).
#include "scribble/style.hpp"

#include <array>

#include "scribble/error.hpp"
#include "scribble/names.hpp"

namespace scribble {
namespace {

using F = StyleFamily;
constexpr std::array<StyleInfo, 13> kStyles{{
    // style, name, family, ink exponent, one stroke, pre-processed by default, Voronoi balance
    {Style::kStipples, "stipples", F::kDots, 1.0, false, false, true},
    {Style::kTsp, "tsp", F::kPointGraph, 0.5, true, true, false},
    {Style::kMst, "mst", F::kPointGraph, 0.5, false, true, false},
    {Style::kDelaunay, "delaunay", F::kPointGraph, 0.5, false, true, true},
    {Style::kVoronoi, "voronoi", F::kPointGraph, 0.5, false, true, true},
    {Style::kCubes, "cubes", F::kPointGraph, 0.5, false, true, true},
    {Style::kOrganic, "organic", F::kPointGraph, 0.5, false, true, true},
    {Style::kCubesEven, "cubes-even", F::kPointGraph, 0.5, false, true, true},
    {Style::kRdEdges, "rd-edges", F::kDensityDivision, 0.5, false, true, false},
    {Style::kRdTree, "rd-tree", F::kDensityDivision, 0.5, false, true, false},
    {Style::kRdMaze, "rd-maze", F::kDensityDivision, 0.5, false, true, false},
    {Style::kRdLoop, "rd-loop", F::kDensityDivision, 0.5, true, true, false},
    {Style::kRdLoopRound, "rd-loop-round", F::kDensityDivision, 0.5, true, true, false},
}};

constexpr bool in_enum_order() {
  for (std::size_t i = 0; i < kStyles.size(); ++i) {
    if (static_cast<std::size_t>(kStyles[i].style) != i) return false;
  }
  return true;
}
static_assert(in_enum_order(), "kStyles rows must follow the order of enum Style");
static_assert(kStyles.back().style == Style::kRdLoopRound, "a style is missing from kStyles");

constexpr std::array<std::string_view, kStyles.size()> style_names() {
  std::array<std::string_view, kStyles.size()> names{};
  for (std::size_t i = 0; i < kStyles.size(); ++i) names[i] = kStyles[i].name;
  return names;
}
constexpr std::array<std::string_view, kStyles.size()> kStyleNames = style_names();

}  // namespace

std::span<const StyleInfo> styles() { return kStyles; }

const StyleInfo& style_info(Style style) {
  const auto i = static_cast<std::size_t>(style);
  if (i >= kStyles.size()) throw Error("style", "not a style");
  return kStyles[i];
}

Style parse_style(std::string_view name) {
  for (const StyleInfo& s : kStyles) {
    if (same_name(s.name, name)) return s.style;
  }
  std::string why = "unknown style '" + std::string(name) + "'";
  if (const std::string hint = did_you_mean(name, kStyleNames); !hint.empty()) why += ", " + hint;
  throw OptionError("style", why + " (" + style_list() + ")");
}

std::string_view style_name(Style style) { return style_info(style).name; }

std::string style_list() {
  std::string out;
  for (const StyleInfo& s : kStyles) {
    if (!out.empty()) out += ", ";
    out += s.name;
  }
  return out;
}

}  // namespace scribble
