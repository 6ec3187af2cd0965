// SPDX-License-Identifier: GPL-3.0-or-later
// decode_image(): which decoder the first bytes choose, and the files none of them read. The
// decoders themselves are tested in png_decoder_test.cpp, jpeg_decoder_test.cpp, ...
#include "formats/image_decoder.h"

#include <catch2/catch.hpp>

#include "formats/bmp_decoder.h"
#include "formats/format_test_support.h"
#include "formats/gif_encoder.h"
#include "formats/image_test_support.h"
#include "formats/jpeg_decoder.h"
#include "formats/png_decoder.h"
#include "formats/pnm_decoder.h"

using namespace morphkit;
using Catch::Contains;
using test::bytes;

namespace {

bool same(const DecodedImage& a, const DecodedImage& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels &&
         a.pixels == b.pixels;
}

std::string error_of(const std::string& file) {
  return test::format_error_message([&] { decode_image(file, "pic.img", ImageMode::kNative); });
}

}  // namespace

TEST_CASE("image decoder: the first bytes choose the decoder, in both modes", "[formats]") {
  const std::string png = test::make_png(2, 1, 8, PNG_COLOR_TYPE_RGB, bytes({9, 8, 7, 6, 5, 4}));
  const std::string jpeg = test::make_jpeg(16, 8, 3, std::string(16 * 8 * 3, '\x40'));
  const std::string pnm = "P6\n1 1\n255\n" + bytes({200, 100, 0});
  std::string bmp = "BM" + std::string(8, '\0') +
                    bytes({54, 0, 0, 0, 40, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 24, 0}) +
                    std::string(24, '\0') + bytes({1, 2, 3, 0});
  for (const ImageMode mode : {ImageMode::kNative, ImageMode::kGrey}) {
    CHECK(same(decode_image(png, "a", mode), decode_png(png, "a", mode)));
    CHECK(same(decode_image(jpeg, "a", mode), decode_jpeg(jpeg, "a", mode)));
    CHECK(same(decode_image(pnm, "a", mode), decode_pnm(pnm, "a", mode)));
    CHECK(same(decode_image(bmp, "a", mode), decode_bmp(bmp, "a", mode)));
  }
  CHECK(decode_image(png, "a", ImageMode::kNative).channels == 3);
  CHECK(decode_image(pnm, "a", ImageMode::kGrey).channels == 1);
}

TEST_CASE("image decoder: a GIF gives the grey levels of its first frame in both modes",
          "[formats][gif]") {
  // Palette colours come out exactly: red is luma 76, black 0.
  RgbaImage first(3, 2, {255, 0, 0, 255});
  first.set(1, 1, {0, 0, 0, 255});
  const std::string gif = encode_gif({first, RgbaImage(3, 2, {0, 0, 255, 255})}, 10);
  for (const ImageMode mode : {ImageMode::kNative, ImageMode::kGrey}) {
    const DecodedImage image = decode_image(gif, "a.gif", mode);
    CHECK((image.width == 3 && image.height == 2 && image.channels == 1));
    CHECK(image.pixels == std::vector<std::uint8_t>{76, 76, 76, 76, 0, 76});
  }
}

TEST_CASE("image decoder: empty files and other formats are FormatErrors naming the file",
          "[formats]") {
  CHECK_THAT(error_of(""), Contains("pic.img: cannot decode image (empty file)"));
  CHECK_THAT(error_of("II*\0 a TIFF"),
             Contains("pic.img: cannot decode image (not a PNG, JPEG, GIF, BMP or PNM file)"));
  CHECK_THAT(error_of("P"), Contains("not a PNG, JPEG, GIF, BMP or PNM file"));
  CHECK_THAT(error_of("\xFF\xD8"), Contains("not a PNG, JPEG, GIF, BMP or PNM file"));
  // What the chosen decoder refuses keeps the name.
  CHECK_THAT(error_of("P5\n4 4\n255\nab"),
             Contains("pic.img: cannot decode image (PNM: truncated"));
  CHECK_THAT(error_of("BM" + std::string(40, '\0')), Contains("pic.img: cannot decode image (BMP"));
  CHECK_THAT(error_of("GIF89a"), Contains("pic.img: "));
  const std::string png = test::make_png(3, 2, 8, PNG_COLOR_TYPE_GRAY, bytes({0, 1, 2, 3, 4, 5}));
  CHECK_THAT(error_of(png.substr(0, png.size() / 2)), Contains("pic.img: cannot decode image ("));
}
