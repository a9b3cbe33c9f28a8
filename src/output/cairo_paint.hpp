// A whole Drawing as Cairo paths, for the PDF writer. The coverage rasteriser (raster.cpp)
// strokes the same geometry (round caps and joins, dots as discs) region by region, so what
// is measured is what is written.
#pragma once

#include <cairo.h>

#include <functional>
#include <string>

#include "scribble/drawing.hpp"

namespace scribble::detail {

// Strokes all lines as one path (round caps and joins; a one-point line is a round dot) and
// fills all dots, in the current source colour and transformation. Lines of width <= 0 and
// dots of diameter <= 0 are skipped.
void paint_drawing(cairo_t* c, const Drawing& drawing);

// A one-page PDF of width_pt x height_pt points, `paint` drawing on it in units of `scale`
// points, without a creation date (same input, same bytes). Throws Error("pdf", ...).
std::string pdf_document(double width_pt, double height_pt, double scale,
                         const std::function<void(cairo_t*)>& paint);

}  // namespace scribble::detail
