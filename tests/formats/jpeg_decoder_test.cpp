// SPDX-License-Identifier: GPL-3.0-or-later
// decode_jpeg() on files written by libjpeg-turbo itself: grey, RGB and CMYK, baseline and
// progressive, both modes, and its errors.
#include "formats/jpeg_decoder.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>

#include "formats/format_test_support.h"
#include "formats/image_test_support.h"

using namespace morphkit;
using Catch::Contains;
using test::make_jpeg;

namespace {

// A 48 x 32 gradient, 3 samples a pixel.
std::string gradient() {
  std::string rgb;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 48; ++x) {
      rgb += static_cast<char>(x * 5), rgb += static_cast<char>(y * 7),
          rgb += static_cast<char>(90);
    }
  }
  return rgb;
}

int worst_difference(const std::vector<std::uint8_t>& a, const std::string& b) {
  int worst = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    worst = std::max(worst, std::abs(a[i] - static_cast<unsigned char>(b[i])));
  }
  return worst;
}

std::string error_of(const std::string& jpeg) {
  return test::format_error_message([&] { decode_jpeg(jpeg, "pic.jpg", ImageMode::kNative); });
}

}  // namespace

TEST_CASE("jpeg decoder: colour and grey files are read close to what was written",
          "[formats][jpeg]") {
  const std::string rgb = gradient();
  const DecodedImage colour = decode_jpeg(make_jpeg(48, 32, 3, rgb), "c.jpg", ImageMode::kNative);
  REQUIRE((colour.width == 48 && colour.height == 32 && colour.channels == 3));
  REQUIRE(colour.pixels.size() == rgb.size());
  CHECK(worst_difference(colour.pixels, rgb) <= 12);  // lossy, but close at quality 95
  // Grey mode of a colour file: one channel, near the luma of the colours.
  const DecodedImage luma = decode_jpeg(make_jpeg(48, 32, 3, rgb), "c.jpg", ImageMode::kGrey);
  REQUIRE((luma.channels == 1 && luma.pixels.size() == 48u * 32u));
  std::string expected;
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    expected += static_cast<char>(rgb_to_grey(static_cast<unsigned char>(rgb[i]),
                                              static_cast<unsigned char>(rgb[i + 1]),
                                              static_cast<unsigned char>(rgb[i + 2])));
  }
  CHECK(worst_difference(luma.pixels, expected) <= 12);
  // A grey file stays one channel in both modes; a flat grey is exact.
  const std::string flat(16 * 16, '\x80');
  for (const ImageMode mode : {ImageMode::kNative, ImageMode::kGrey}) {
    const DecodedImage g = decode_jpeg(make_jpeg(16, 16, 1, flat), "g.jpg", mode);
    CHECK(g.channels == 1);
    CHECK(g.pixels == std::vector<std::uint8_t>(flat.begin(), flat.end()));
  }
}

TEST_CASE("jpeg decoder: a progressive file decodes to the same pixels as a baseline one",
          "[formats][jpeg]") {
  const std::string rgb = gradient();
  const DecodedImage baseline = decode_jpeg(make_jpeg(48, 32, 3, rgb), "b", ImageMode::kNative);
  const DecodedImage progressive =
      decode_jpeg(make_jpeg(48, 32, 3, rgb, 95, true), "p", ImageMode::kNative);
  CHECK(progressive.channels == 3);
  CHECK(progressive.pixels == baseline.pixels);
}

TEST_CASE("jpeg decoder: CMYK files use OpenCV's conversion k - (255 - c) k / 256",
          "[formats][jpeg]") {
  // Flat C = 255, M = 0, Y = 128, K = 200: R = 200, G = 200 - 199 = 1, B = 200 - 99 = 101.
  std::string cmyk;
  for (int i = 0; i < 16 * 16; ++i) cmyk += test::bytes({255, 0, 128, 200});
  const std::string jpeg = make_jpeg(16, 16, 4, cmyk);
  const DecodedImage colour = decode_jpeg(jpeg, "k.jpg", ImageMode::kNative);
  REQUIRE((colour.channels == 3 && colour.width == 16));
  const std::vector<int> p = test::pixel(colour, 7, 7);
  CHECK(std::abs(p[0] - 200) <= 2);
  CHECK(std::abs(p[1] - 1) <= 2);
  CHECK(std::abs(p[2] - 101) <= 2);
  const DecodedImage grey = decode_jpeg(jpeg, "k.jpg", ImageMode::kGrey);
  REQUIRE(grey.channels == 1);
  CHECK(grey.pixels[7 * 16 + 7] == rgb_to_grey(p[0], p[1], p[2]));
}

TEST_CASE("jpeg decoder: a file cut in its pixel data decodes what it can", "[formats][jpeg]") {
  const std::string jpeg = make_jpeg(48, 32, 3, gradient());
  const DecodedImage image =
      decode_jpeg(jpeg.substr(0, jpeg.size() * 2 / 3), "cut.jpg", ImageMode::kNative);
  CHECK((image.width == 48 && image.height == 32 && image.channels == 3));
  CHECK(image.pixels.size() == 48u * 32u * 3u);
}

TEST_CASE("jpeg decoder: unreadable and oversized files are FormatErrors naming the file",
          "[formats][jpeg]") {
  const std::string jpeg = make_jpeg(16, 16, 1, std::string(256, '\x80'));
  CHECK_THAT(error_of(jpeg.substr(0, 40)), Contains("pic.jpg: cannot decode image ("));
  CHECK_THAT(error_of("\xFF\xD8\xFF junk"), Contains("pic.jpg: cannot decode image ("));
  CHECK_THAT(error_of(""), Contains("pic.jpg: cannot decode image ("));
  // The frame header (SOF0: FF C0, length, precision, height, width) declares 65500 x 65500.
  std::string huge = jpeg;
  const std::size_t sof = huge.find("\xFF\xC0");
  REQUIRE(sof != std::string::npos);
  huge.replace(sof + 5, 4, test::bytes({0xFF, 0xDC, 0xFF, 0xDC}));
  CHECK_THAT(error_of(huge),
             Contains("pic.jpg: image of 65500 by 65500 pixels is too large to decode"));
}
