// evaluate_colour(): nothing drawn on a white photo is a perfect match, a pen's own flat tint
// matches its own drawing, and colour errors grow with the colour difference.
#include "scribble/evaluate_colour.hpp"

#include <gtest/gtest.h>

#include "scribble/error.hpp"

namespace scribble {
namespace {

Image flat(const Rgb& c, int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.grey.assign(static_cast<std::size_t>(w) * h, static_cast<float>(c.g));
  for (std::size_t i = 0; i < img.grey.size(); ++i) {
    img.rgb.insert(img.rgb.end(),
                   {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b)});
  }
  return img;
}

// A frame filled by one pen: a line as wide as the frame.
InkLayer filled(const Pen& pen, int w, int h) {
  Drawing d;
  d.width = w;
  d.height = h;
  d.line_width = 2.0 * h;
  d.lines.push_back({{{-10.0, h / 2.0}, {w + 10.0, h / 2.0}}, false});
  return {d, pen};
}

TEST(EvaluateColour, WhiteOnWhiteAndAPensOwnColour) {
  const Pen cyan = parse_pens("cyan")[0];
  ColourEvalOptions o;
  o.sigmas = {0.0, 2.0};
  Drawing empty;
  empty.width = 32, empty.height = 24;
  const ColourReport white = evaluate_colour({{empty, cyan}}, flat({1, 1, 1}, 32, 24), {}, o);
  ASSERT_EQ(white.per_sigma.size(), 2u);
  EXPECT_NEAR(white.per_sigma[1].mean_de76, 0.0, 1e-6);
  const ColourReport own =
      evaluate_colour({filled(cyan, 32, 24)}, flat(cyan.colour, 32, 24), {32.0 * 24.0}, o);
  EXPECT_LT(own.per_sigma[0].mean_de2000, 0.5);
  EXPECT_NEAR(own.ink_ratio[0], 1.0, 1e-3);
  const ColourReport wrong =
      evaluate_colour({filled(cyan, 32, 24)}, flat({1, 1, 1}, 32, 24), {}, o);
  EXPECT_GT(wrong.per_sigma[0].mean_de76, 30.0);
  EXPECT_GT(wrong.per_sigma[0].lightness_mae, 5.0);
  EXPECT_GE(wrong.per_sigma[0].p95_de76, wrong.per_sigma[0].mean_de76 - 1e-9);
}

TEST(EvaluateColour, RefusesMismatchedFramesAndMissingSpacing) {
  const Pen cyan = parse_pens("cyan")[0];
  ColourEvalOptions o;
  o.sigmas = {1.0};
  EXPECT_THROW(evaluate_colour({filled(cyan, 32, 32)}, flat({1, 1, 1}, 32, 24), {}, o), Error);
  EXPECT_THROW(evaluate_colour({}, flat({1, 1, 1}, 32, 24), {}, o), Error);
  ColourEvalOptions none;
  EXPECT_THROW(evaluate_colour({filled(cyan, 32, 24)}, flat({1, 1, 1}, 32, 24), {}, none),
               OptionError);
}

}  // namespace
}  // namespace scribble
