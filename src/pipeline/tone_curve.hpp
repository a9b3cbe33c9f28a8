// The global half of render()'s tone calibration: a monotone tone correction d -> g(d) applied
// to the darkness before pre-processing, like a printer's linearisation, updated from each
// render's measured tone curve (render.cpp has the local half and the passes).
#pragma once

#include <vector>

#include "scribble/density.hpp"
#include "scribble/evaluate.hpp"

namespace scribble::detail {

// g on [0, 1], piecewise linear on a uniform grid of kLutSize values; g may exceed 1 (the
// darkest tones may need more stipples than darkness 1 gets), up to kLutMax.
using Lut = std::vector<double>;
constexpr int kLutSize = 257;
constexpr double kLutMax = 3.0;

Lut identity_lut();

// g(d), linear beyond d = 1 along the last segment (the inversion asks there for the darkest
// tones).
double lookup(const Lut& g, double d);

// The darkness through g, divided by max(1, g(1)): stippling only sees relative density.
DensityMap corrected(const DensityMap& dark, const Lut& g);

// The non-decreasing least-squares fit of the bins' rendered means, weighted by their pixels
// (pool adjacent violators), one value per bin.
std::vector<double> monotone_fit(const std::vector<ToneBin>& bins);

// g_new(d) = g(r^-1(d)) from a measured tone curve r (bins of target darkness; bins of fewer
// than 16 pixels are left out): the input that rendered as d last time. r is the monotone fit;
// beyond its dark end it is extended with its last slope (at least 1/4). Fewer than two bins:
// g unchanged.
Lut update_lut(const Lut& g, const std::vector<ToneBin>& curve);

}  // namespace scribble::detail
