// Colour fidelity of a multi-pen drawing (docs/evaluate.md): the pens' layers composited under
// the multiply model on the photo's grid, composite and photo blurred alike in linear light,
// then compared per pixel in CIELAB.
#pragma once

#include <string>
#include <vector>

#include "scribble/colour.hpp"
#include "scribble/image.hpp"
#include "scribble/write.hpp"

namespace scribble {

struct ColourEvalOptions {
  // Blur widths (photo pixels, >= 0). Empty: spacing_factors * h, h = sqrt(W H / point_count).
  std::vector<double> sigmas;
  int point_count = 0;  // all pens' points together; needed when `sigmas` is empty
  std::vector<double> spacing_factors = {1.0, 2.0};
  int supersample = 4;  // rasteriser samples per pixel side, 1..16
  // Throws OptionError naming the field.
  void validate() const;
};

struct ColourSigmaReport {
  double sigma = 0.0;
  double mean_de76 = 0.0, p95_de76 = 0.0;      // CIE76 over all pixels
  double mean_de2000 = 0.0, p95_de2000 = 0.0;  // CIEDE2000
  double lightness_mae = 0.0;                  // mean |L*(composite) - L*(photo)|, L* units
};

struct ColourReport {
  int width = 0, height = 0;
  double spacing = 0.0;  // h, 0 when sigmas were given
  std::vector<ColourSigmaReport> per_sigma;
  // Per layer: the ink its drawing lays down on the photo's grid (pixel^2), and that over the
  // layer's target when `target_ink` was given (else 0).
  std::vector<double> ink;
  std::vector<double> ink_ratio;
};

// `layers` in the photo's frame (each drawing's frame scaled uniformly onto the photo, as
// evaluate() does); `photo` its rgb (grey images as neutral). `target_ink` (per layer, or
// empty) gives ink_ratio. Throws Error("evaluate", ...) for no layers or a frame whose aspect
// ratio is not the photo's, and as rasterize().
ColourReport evaluate_colour(const std::vector<InkLayer>& layers, const Image& photo,
                             const std::vector<double>& target_ink,
                             const ColourEvalOptions& options);

}  // namespace scribble
