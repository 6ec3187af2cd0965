// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/png_image.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "formats/format_test_support.h"
#include "formats/image_decoder.h"
#include "formats/image_test_support.h"

using namespace morphkit;

namespace {

RgbaImage pattern(int w, int h) {
  RgbaImage img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.set(x, y,
              {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 11),
               static_cast<std::uint8_t>(x ^ y), static_cast<std::uint8_t>(255 - x - y)});
  return img;
}

}  // namespace

TEST_CASE("png image: RGBA round trip is exact at every compression level", "[png]") {
  test::ScratchDir dir;
  const RgbaImage img = pattern(37, 21);
  for (const int level : {0, 1, 9}) {
    write_png(dir.path("a.png"), img, level);
    const RgbaImage back = read_rgba_image(dir.path("a.png"));
    CHECK(back.width == 37);
    CHECK(back.height == 21);
    CHECK(back.pixels == img.pixels);
  }
  CHECK(encode_png(img, 1) == encode_png(img, 1));  // deterministic bytes
  CHECK(encode_png(img, 1).compare(1, 3, "PNG") == 0);
  CHECK_THROWS_AS(encode_png(RgbaImage(), 1), InvalidInput);
  CHECK_THROWS_AS(encode_png(img, 10), InvalidInput);
}

TEST_CASE("png image: an RGBA PNG of libpng reads exactly and encodes back to the same pixels",
          "[png]") {
  const std::string rgba = test::bytes({1, 2, 3, 4, 250, 251, 252, 0, 9, 8, 7, 128, 0, 0, 0, 255});
  test::ScratchDir dir;
  test::write_file(dir.path("a.png"), test::make_png(2, 2, 8, PNG_COLOR_TYPE_RGBA, rgba));
  const RgbaImage texture = read_rgba_image(dir.path("a.png"));
  CHECK(texture.pixels == std::vector<std::uint8_t>(rgba.begin(), rgba.end()));
  const DecodedImage again = decode_image(encode_png(texture), "b", ImageMode::kNative);
  CHECK(again.channels == 4);
  CHECK(again.pixels == texture.pixels);
}

TEST_CASE("png image: a JPEG texture reads as opaque RGBA", "[png][jpeg]") {
  std::string rgb;
  for (int i = 0; i < 48 * 32; ++i) rgb += test::bytes({i % 48 * 5, i / 48 * 7, 90});
  test::ScratchDir dir;
  test::write_file(dir.path("t.jpg"), test::make_jpeg(48, 32, 3, rgb));
  const RgbaImage texture = read_rgba_image(dir.path("t.jpg"));
  CHECK((texture.width == 48 && texture.height == 32 && texture.at(5, 5).a == 255));
}

TEST_CASE("png image: grey silhouettes read as opaque RGBA", "[png]") {
  const RgbaImage img =
      read_rgba_image(std::string(MORPHKIT_TESTDATA_DIR) + "/silhouettes/human.png");
  REQUIRE(img.width == 128);
  REQUIRE(img.height == 128);
  const Rgba8 p = img.at(0, 0);
  CHECK(p.r == p.g);
  CHECK(p.g == p.b);
  CHECK(p.a == 255);
}

TEST_CASE("png image: missing and undecodable files are FormatErrors naming the file", "[png]") {
  test::ScratchDir dir;
  CHECK_THAT(test::format_error_message([&] { read_rgba_image(dir.path("none.png")); }),
             Catch::Contains("none.png"));
  test::write_file(dir.path("junk.png"), "not an image");
  CHECK_THAT(test::format_error_message([&] { read_rgba_image(dir.path("junk.png")); }),
             Catch::Contains("cannot decode"));
  const std::string png =
      test::make_png(3, 2, 8, PNG_COLOR_TYPE_GRAY, test::bytes({0, 1, 2, 3, 4, 5}));
  test::write_file(dir.path("cut.png"), png.substr(0, 30));
  CHECK_THAT(test::format_error_message([&] { read_rgba_image(dir.path("cut.png")); }),
             Catch::Contains(dir.path("cut.png") + ": cannot decode image"));
}
