// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/png_image.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "formats/format_test_support.h"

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
}
