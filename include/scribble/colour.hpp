// Colour: pens, sRGB <-> linear light <-> CIELAB, colour differences, and the separation of a
// colour photo into one coverage map per pen under the multiply model (docs/colour.md).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "scribble/density.hpp"
#include "scribble/image.hpp"
#include "scribble/progress.hpp"

namespace scribble {

// An sRGB colour, each channel gamma-encoded in [0, 1].
struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
};

// "#rrggbb" of `colour` (channels clamped to [0, 1] and rounded): pen names, SVG colours.
std::string hex_colour(const Rgb& colour);

// CIELAB under D65 (L* 0..100).
struct Lab {
  double l = 0.0, a = 0.0, b = 0.0;
};

// CIELAB (D65) of a colour given in linear-light sRGB channels (each >= 0).
Lab lab_from_linear(const std::array<double, 3>& linear);

// CIE76: the Euclidean distance in CIELAB.
double delta_e76(const Lab& x, const Lab& y);
// CIEDE2000 (Sharma, Wu, Dalal 2005), kL = kC = kH = 1.
double delta_e2000(const Lab& x, const Lab& y);

// A pen: its layer's name, its ink's colour, and optionally its tip width (mm; 0: the render's
// pen width, or none).
struct Pen {
  std::string name;
  Rgb colour;
  double width_mm = 0.0;
};

// Pens from text: a set name ("cmyk": cyan, magenta, yellow, black; "cmy"; "black"), or a
// comma-separated list of colours, each "#rrggbb", "#rgb" or a colour name (colour_names()).
// Names, case-insensitive. Throws OptionError("pens", ...) for anything else, for no pen, for
// more than kMaxPens, a white pen (it lays down no ink), or the same colour twice.
std::vector<Pen> parse_pens(std::string_view text);
constexpr int kMaxPens = 8;

// A pen file: one pen per line, "name colour [width_mm]" (colour as in parse_pens), blank lines
// and lines starting with '#' skipped. Throws Error(path, "line N: ...") on a bad line and as
// parse_pens on the pens it gives.
std::vector<Pen> read_pen_file(const std::string& path);
std::vector<Pen> parse_pen_file(std::string_view text, const std::string& name);

// The colour names parse_pens knows (for help texts and did-you-mean).
std::vector<std::string_view> colour_names();

// An image's colour, per pixel sRGB-encoded: image.rgb when it has colour, else its grey.
Rgb pixel_colour(const Image& image, std::size_t index);

struct SeparationOptions {
  // Weight w of the ink penalty w sum c_k + (w / 10) sum c_k^2 / 2 against half the squared
  // CIELAB error: among colours that match equally, the one with least ink wins (black
  // generation: a grey goes to a black pen rather than to cyan, magenta and yellow). It costs
  // about w / 70 in Delta E; > 0 keeps the solution unique and smooth.
  double ink_weight = 1.0;
  // Coverage is solved on a grid of this many levels per sRGB channel and interpolated
  // tetrahedrally (3..65): colours close in the photo get coverages close on paper, so stipples
  // do not flicker between pens.
  int grid = 33;
  void validate() const;
};

// One coverage map per pen (darkness = coverage in [0, 1]), in the order of the pens.
struct Separation {
  std::vector<DensityMap> coverage;
};

// Solves each pixel's coverages c_k in [0, 1] so that the multiply model's reflectance
// prod_k (1 - c_k (1 - p_k)) (per linear-light channel, p_k the pen's linear colour) is closest
// to the photo's colour in CIELAB, plus the ink penalty (SeparationOptions::ink_weight).
// REQUIRES: 1..kMaxPens pens. A grey image is separated as neutral colours. Cost: grid^3 small
// solves plus a tetrahedral lookup per pixel.
Separation separate(const Image& image, const std::vector<Pen>& pens,
                    const SeparationOptions& options = {});

// What a pen's ink takes from each linear channel, 1 - linear(colour): under the multiply model
// coverage c of the pen multiplies the light below it by 1 - c * absorption.
std::array<double, 3> absorption(const Rgb& colour);

// The multiply model for one colour: the linear reflectance of coverages `c` (one per pen).
std::array<double, 3> multiply_reflectance(const std::vector<Pen>& pens,
                                           const std::vector<double>& c);

}  // namespace scribble
