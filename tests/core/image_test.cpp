// Image decoding: every supported format loads with the right values, hostile files give
// clear errors. Test files are encoded here with libpng/libjpeg, not checked in.
#include "scribble/image.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <cstddef>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "scribble/error.hpp"
#include "support/encode.hpp"
#include "support/synthetic.hpp"

namespace scribble {
namespace {

using test::Bytes;
using test::encode_jpeg;
using test::encode_png;

Bytes text(const std::string& s) { return Bytes(s.begin(), s.end()); }

TEST(ImageTest, Png8BitGrey) {
  const Image img =
      decode_image(encode_png(3, 2, PNG_COLOR_TYPE_GRAY, 8, {0, 128, 255, 10, 20, 30}), "t");
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 2);
  EXPECT_NEAR(img.at(0, 0), 0.0, 1e-6);
  EXPECT_NEAR(img.at(1, 0), 128 / 255.0, 1e-6);
  EXPECT_NEAR(img.at(2, 0), 1.0, 1e-6);
  EXPECT_NEAR(img.at(2, 1), 30 / 255.0, 1e-6);
}

TEST(ImageTest, Png16BitGrey) {
  // 16-bit big-endian samples: 0x0000 black, 0xffff white, 0x8080 ~ mid grey.
  const Image img =
      decode_image(encode_png(3, 1, PNG_COLOR_TYPE_GRAY, 16, {0, 0, 0xff, 0xff, 0x80, 0x80}), "t");
  EXPECT_NEAR(img.at(0, 0), 0.0, 1e-6);
  EXPECT_NEAR(img.at(1, 0), 1.0, 1e-6);
  EXPECT_NEAR(img.at(2, 0), 0.5, 0.02);
}

TEST(ImageTest, PngRgbUsesRec601Luma) {
  const Image img =
      decode_image(encode_png(3, 1, PNG_COLOR_TYPE_RGB, 8, {255, 0, 0, 0, 255, 0, 0, 0, 255}), "t");
  EXPECT_NEAR(img.at(0, 0), 0.299, 0.005);
  EXPECT_NEAR(img.at(1, 0), 0.587, 0.005);
  EXPECT_NEAR(img.at(2, 0), 0.114, 0.005);
}

TEST(ImageTest, KeepColourHoldsTheCompositedRgb) {
  LoadOptions keep;
  keep.keep_colour = true;
  const Bytes png =
      encode_png(2, 1, PNG_COLOR_TYPE_RGB_ALPHA, 8, {255, 0, 0, 255, 0, 0, 255, 0}, {}, {});
  EXPECT_TRUE(decode_image(png, "t").rgb.empty());  // only when asked
  const Image img = decode_image(png, "t", keep);
  ASSERT_EQ(img.rgb.size(), 6u);
  EXPECT_NEAR(img.rgb[0], 1.0, 1e-6);  // opaque red
  EXPECT_NEAR(img.rgb[1], 0.0, 1e-6);
  EXPECT_NEAR(img.rgb[3], 1.0, 1e-6);  // transparent blue is white
  EXPECT_NEAR(img.rgb[5], 1.0, 1e-6);
  EXPECT_NEAR(img.at(0, 0), 0.299, 0.005);  // the grey is unchanged
  const Image jpeg = decode_image(encode_jpeg(1, 1, 3, {0, 0, 255}), "t", keep);
  ASSERT_EQ(jpeg.rgb.size(), 3u);
  EXPECT_GT(jpeg.rgb[2], 0.9);
  const Image p6 = decode_image(text("P3 1 1 255 0 255 0\n"), "t", keep);
  ASSERT_EQ(p6.rgb.size(), 3u);
  EXPECT_NEAR(p6.rgb[1], 1.0, 1e-6);
  EXPECT_TRUE(decode_image(text("P2 1 1 255 7\n"), "t", keep).rgb.empty());  // grey stays grey
  const std::vector<float> samples = {0.f, 0.5f, 1.f};
  const Image mem = image_from_samples(samples, 1, 1, 3, "m", keep);
  ASSERT_EQ(mem.rgb.size(), 3u);
  EXPECT_NEAR(mem.rgb[1], 0.5, 1e-6);
}

TEST(ImageTest, PngAlphaCompositesOnWhite) {
  // Black at alpha 0 is white; black at alpha 128 is ~half grey; opaque black stays black.
  const Image img = decode_image(
      encode_png(3, 1, PNG_COLOR_TYPE_RGB_ALPHA, 8, {0, 0, 0, 0, 0, 0, 0, 128, 0, 0, 0, 255}), "t");
  EXPECT_NEAR(img.at(0, 0), 1.0, 1e-6);
  EXPECT_NEAR(img.at(1, 0), 1.0 - 128 / 255.0, 0.01);
  EXPECT_NEAR(img.at(2, 0), 0.0, 1e-6);
  const Image ga =
      decode_image(encode_png(2, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, {0, 0, 0, 255}), "t");
  EXPECT_NEAR(ga.at(0, 0), 1.0, 1e-6);
  EXPECT_NEAR(ga.at(1, 0), 0.0, 1e-6);
}

TEST(ImageTest, PngPaletteWithTransparency) {
  std::vector<png_color> palette{{0, 0, 0}, {255, 255, 255}, {0, 0, 0}};
  const Image img = decode_image(
      encode_png(3, 1, PNG_COLOR_TYPE_PALETTE, 8, {0, 1, 2}, palette, {255, 255, 0}), "t");
  EXPECT_NEAR(img.at(0, 0), 0.0, 1e-6);
  EXPECT_NEAR(img.at(1, 0), 1.0, 1e-6);
  EXPECT_NEAR(img.at(2, 0), 1.0, 1e-6);  // transparent black entry composites to white
}

TEST(ImageTest, Png1BitGrey) {
  const Image img = decode_image(encode_png(8, 1, PNG_COLOR_TYPE_GRAY, 1, {0b10100000}), "t");
  EXPECT_NEAR(img.at(0, 0), 1.0, 1e-6);
  EXPECT_NEAR(img.at(1, 0), 0.0, 1e-6);
  EXPECT_NEAR(img.at(2, 0), 1.0, 1e-6);
}

TEST(ImageTest, JpegGreyAndRgb) {
  Bytes grey(16 * 8, 200);
  const Image g = decode_image(encode_jpeg(16, 8, 1, grey), "t.jpg");
  ASSERT_EQ(g.width, 16);
  ASSERT_EQ(g.height, 8);
  EXPECT_NEAR(g.at(5, 5), 200 / 255.0, 0.02);
  Bytes rgb;
  for (int i = 0; i < 16 * 8; ++i) rgb.insert(rgb.end(), {0, 255, 0});
  const Image c = decode_image(encode_jpeg(16, 8, 3, rgb), "t.jpg");
  EXPECT_NEAR(c.at(3, 3), 0.587, 0.03);
}

TEST(ImageTest, PnmAllKinds) {
  const Image p1 = decode_image(text("P1\n# c\n3 1\n1 0 1\n"), "t");
  EXPECT_NEAR(p1.at(0, 0), 0.0, 1e-6);
  EXPECT_NEAR(p1.at(1, 0), 1.0, 1e-6);
  const Image p2 = decode_image(text("P2 2 1 10 0 5\n"), "t");
  EXPECT_NEAR(p2.at(1, 0), 0.5, 1e-6);
  const Image p3 = decode_image(text("P3 1 1 255 255 0 0\n"), "t");
  EXPECT_NEAR(p3.at(0, 0), 0.299, 1e-3);
  Bytes p4 = text("P4 8 1\n");
  p4.push_back(0b01000000);
  EXPECT_NEAR(decode_image(p4, "t").at(1, 0), 0.0, 1e-6);
  Bytes p5 = text("P5 2 1 255\n");
  p5.insert(p5.end(), {0, 255});
  EXPECT_NEAR(decode_image(p5, "t").at(1, 0), 1.0, 1e-6);
  Bytes p5_16 = text("P5 1 1 65535\n");
  p5_16.insert(p5_16.end(), {0x80, 0x00});
  EXPECT_NEAR(decode_image(p5_16, "t").at(0, 0), 0.5, 1e-3);
  Bytes p6 = text("P6 1 1 255\n");
  p6.insert(p6.end(), {0, 0, 255});
  EXPECT_NEAR(decode_image(p6, "t").at(0, 0), 0.114, 1e-3);
}

// Netpbm: a comment may stand between the maxval and the single whitespace before the
// raster; its newline is that whitespace.
TEST(ImageTest, PnmCommentAfterMaxval) {
  Bytes p5 = text("P5 2 1 255# written by a camera\n");
  p5.insert(p5.end(), {0, 255});
  const Image img = decode_image(p5, "t");
  EXPECT_NEAR(img.at(0, 0), 0.0, 1e-6);
  EXPECT_NEAR(img.at(1, 0), 1.0, 1e-6);
  Bytes p6 = text("P6 1 1\n# size\n255# maxval\r");
  p6.insert(p6.end(), {0, 0, 255});
  EXPECT_NEAR(decode_image(p6, "t").at(0, 0), 0.114, 1e-3);
}

void expect_error(const Bytes& bytes, const std::string& needle) {
  try {
    decode_image(bytes, "bad.png");
    ADD_FAILURE() << "no error for " << needle;
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "bad.png");
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

// libjpeg fills what a truncated file lacks with grey and only warns: that is an error here,
// as a truncated PNG is.
TEST(ImageTest, TruncatedJpegIsRefused) {
  Bytes grey(64 * 64);
  for (std::size_t i = 0; i < grey.size(); ++i) grey[i] = static_cast<std::uint8_t>(i * 13);
  const Bytes whole = encode_jpeg(64, 64, 1, grey);
  EXPECT_NO_THROW(decode_image(whole, "bad.png"));
  for (std::size_t keep : {whole.size() / 2, whole.size() - 3}) {
    expect_error(Bytes(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(keep)),
                 "corrupt JPEG");
  }
}

TEST(ImageTest, HostileInputsGiveClearErrors) {
  expect_error({}, "empty file");
  expect_error(text("hello, I am not an image\n"), "not a PNG, JPEG or PNM image");
  Bytes png = encode_png(64, 64, PNG_COLOR_TYPE_GRAY, 8, Bytes(64 * 64, 7));
  Bytes truncated(png.begin(), png.begin() + static_cast<std::ptrdiff_t>(png.size() / 2));
  expect_error(truncated, "PNG");
  Bytes header_only(png.begin(), png.begin() + 20);
  expect_error(header_only, "PNG");
  expect_error(text("P5 100000 100000 255\n"), "limit");  // huge declared size
  expect_error(text("P5 10 10 255\nabc"), "truncated");
  expect_error(text("P2 2 2 255 1 2 3\n"), "truncated sample");
  expect_error(text("P2 1 1 10 11\n"), "exceeds maxval");
  expect_error(text("P5 0 10 255\n"), "zero width");
  expect_error(Bytes{0xff, 0xd8, 0xff, 0xe0, 0, 0}, "JPEG");
}

TEST(ImageTest, HugeDeclaredPngSizeRefusedBeforeAllocating) {
  // A valid PNG header declaring 2^19 x 2^19 pixels (under libpng's own 10^6 limit), no data.
  Bytes png = encode_png(1, 1, PNG_COLOR_TYPE_GRAY, 8, {0});
  // IHDR width/height are at bytes 16..23; patch and fix the CRC so libpng accepts it.
  const std::uint32_t big = 1u << 19;
  for (int k = 0; k < 4; ++k) {
    png[16 + k] = static_cast<std::uint8_t>(big >> (24 - 8 * k));
    png[20 + k] = static_cast<std::uint8_t>(big >> (24 - 8 * k));
  }
  const std::uint32_t crc = static_cast<std::uint32_t>(crc32(0, &png[12], 17));
  for (int k = 0; k < 4; ++k) png[29 + k] = static_cast<std::uint8_t>(crc >> (24 - 8 * k));
  expect_error(png, "limit");
  LoadOptions tight;
  tight.max_pixels = 10;
  EXPECT_THROW(decode_image(encode_png(4, 4, PNG_COLOR_TYPE_GRAY, 8, Bytes(16, 0)), "t", tight),
               Error);
}

TEST(ImageTest, LoadImageFileErrors) {
  const std::string dir = test::temp_dir();
  EXPECT_THROW(load_image(dir + "/missing.png"), Error);
  EXPECT_THROW(load_image(dir), Error);  // a directory
  { std::ofstream(dir + "/zero.png"); }
  EXPECT_THROW(load_image(dir + "/zero.png"), Error);
  { std::ofstream(dir + "/text.png") << "not a png"; }
  EXPECT_THROW(load_image(dir + "/text.png"), Error);
}

TEST(ImageTest, SampleIsTheShippedCamera) {
  const Image sample = sample_image();
  EXPECT_EQ(sample.width, 512);
  EXPECT_EQ(sample.height, 512);
  const Image camera = load_image(test::data_path("camera.png"));
  ASSERT_EQ(camera.grey.size(), sample.grey.size());
  EXPECT_EQ(camera.grey, sample.grey);
}

TEST(ImageTest, SharedColourPhotoLoads) {
  const std::string coffee_path = test::shared_path("images/coffee.png");
  SCRIBBLE_SKIP_WITHOUT_SHARED(coffee_path);
  const Image coffee = load_image(coffee_path);
  EXPECT_EQ(coffee.width, 600);
  EXPECT_EQ(coffee.height, 400);
}

TEST(ImageTest, WriteGreyPngRoundTrips) {
  const std::string path = test::temp_dir() + "/g.png";
  std::vector<std::uint8_t> grey{0, 64, 128, 255, 1, 2};
  write_grey_png(grey, 3, 2, path);
  const Image img = load_image(path);
  ASSERT_EQ(img.width, 3);
  for (std::size_t i = 0; i < grey.size(); ++i) EXPECT_NEAR(img.grey[i] * 255.0, grey[i], 1e-3);
}

TEST(ImageTest, SamplesConvertAsDecodedPixels) {
  // Grey, grey + alpha, RGB and RGBA samples in 0..1: luma and compositing as the decoders.
  const Image grey = image_from_samples(std::vector<float>{0.0f, 0.5f, 1.0f, 2.0f}, 2, 2, 1);
  ASSERT_EQ(grey.width, 2);
  ASSERT_EQ(grey.height, 2);
  EXPECT_FLOAT_EQ(grey.at(1, 0), 0.5f);
  EXPECT_FLOAT_EQ(grey.at(1, 1), 1.0f);  // clamped
  const Image rgb = image_from_samples(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1}, 3, 1, 3);
  EXPECT_NEAR(rgb.at(0, 0), 0.299, 1e-6);
  EXPECT_NEAR(rgb.at(1, 0), 0.587, 1e-6);
  EXPECT_NEAR(rgb.at(2, 0), 0.114, 1e-6);
  const Image ga = image_from_samples(std::vector<float>{0, 0, 0, 0.5f, 0, 1}, 3, 1, 2);
  EXPECT_NEAR(ga.at(0, 0), 1.0, 1e-6);  // transparent black on white
  EXPECT_NEAR(ga.at(1, 0), 0.5, 1e-6);
  EXPECT_NEAR(ga.at(2, 0), 0.0, 1e-6);
  // The same pixels as a decoded 8-bit RGBA PNG give the same grey.
  const std::vector<std::uint8_t> rgba = {200, 100, 50, 128};
  const Image png = decode_image(encode_png(1, 1, PNG_COLOR_TYPE_RGB_ALPHA, 8, rgba), "t");
  const Image mem = image_from_samples(
      std::vector<float>{200 / 255.0f, 100 / 255.0f, 50 / 255.0f, 128 / 255.0f}, 1, 1, 4);
  EXPECT_NEAR(mem.at(0, 0), png.at(0, 0), 1e-6);
}

TEST(ImageTest, SamplesWithABadShapeOrValueAreRefused) {
  auto fails = [](std::vector<float> s, int w, int h, int c) {
    try {
      image_from_samples(s, w, h, c, "array");
    } catch (const Error& e) {
      return std::string(e.what()).rfind("array: ", 0) == 0;
    }
    return false;
  };
  EXPECT_TRUE(fails({0, 0, 0}, 2, 2, 1));  // too few samples
  EXPECT_TRUE(fails({0, 0, 0, 0, 0}, 1, 1, 5));
  EXPECT_TRUE(fails({}, 0, 0, 1));
  EXPECT_TRUE(fails({std::numeric_limits<float>::quiet_NaN()}, 1, 1, 1));
}

}  // namespace
}  // namespace scribble
