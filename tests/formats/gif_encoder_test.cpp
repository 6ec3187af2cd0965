// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/gif_encoder.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/errors.h"
#include "formats/gif_decoder.h"

using namespace morphkit;

namespace {

int luma(Rgba8 c) { return static_cast<int>(std::lround(0.299 * c.r + 0.587 * c.g + 0.114 * c.b)); }

}  // namespace

TEST_CASE("gif encoder: palette colours survive exactly, through LZW table resets", "[gif]") {
  // Random palette colours (red and blue in steps of 51, green 0 or 255) on 300 x 200 pixels:
  // far more than 4096 LZW codes, so the encoder must emit clear codes; decode_gif() reads it
  // back (first frame, as luma).
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> level(0, 5), coin(0, 1);
  RgbaImage img(300, 200);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 300; ++x)
      img.set(
          x, y,
          {static_cast<std::uint8_t>(51 * level(rng)), static_cast<std::uint8_t>(255 * coin(rng)),
           static_cast<std::uint8_t>(51 * level(rng)), 255});
  const std::string gif = encode_gif({img, RgbaImage(300, 200, {0, 0, 0, 255})}, 8);
  CHECK(gif.compare(0, 6, "GIF89a") == 0);
  CHECK(gif.back() == ';');
  const GreyImage back = decode_gif(gif, "test.gif");
  REQUIRE(back.width == 300);
  REQUIRE(back.height == 200);
  int wrong = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 300; ++x) wrong += back.pixels[y * 300 + x] != luma(img.at(x, y));
  CHECK(wrong == 0);
  CHECK(encode_gif({img}, 8) == encode_gif({img}, 8));
}

TEST_CASE("gif encoder: transparency shows the background; mid tones are dithered", "[gif]") {
  const GreyImage white = decode_gif(encode_gif({RgbaImage(16, 16)}, 5, {255, 255, 255, 255}), "t");
  CHECK(white.pixels[0] == 255);
  // Grey 128 is not on the palette: the dither mixes neighbours so the mean stays close.
  const GreyImage grey = decode_gif(encode_gif({RgbaImage(16, 16, {128, 128, 128, 255})}, 5), "g");
  double mean = 0;
  for (std::uint8_t v : grey.pixels) mean += v / 256.0;
  CHECK(mean == Approx(128).margin(6));
  CHECK_THROWS_AS(encode_gif({}, 5), InvalidInput);
  CHECK_THROWS_AS(encode_gif({RgbaImage(4, 4), RgbaImage(5, 4)}, 5), InvalidInput);
}
