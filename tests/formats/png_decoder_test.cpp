// SPDX-License-Identifier: GPL-3.0-or-later
// decode_png() on files written by libpng itself: every colour type and depth, both modes.
#include "formats/png_decoder.h"

#include <catch2/catch.hpp>
#include <random>

#include "formats/format_test_support.h"
#include "formats/image_test_support.h"

using namespace morphkit;
using Catch::Contains;
using test::bytes;
using test::make_png;

namespace {

std::vector<std::uint8_t> as_pixels(const std::string& s) {
  return std::vector<std::uint8_t>(s.begin(), s.end());
}

std::string error_of(const std::string& png) {
  return test::format_error_message([&] { decode_png(png, "pic.png", ImageMode::kNative); });
}

}  // namespace

TEST_CASE("png decoder: grey, RGB, RGBA and grey-alpha samples", "[formats][png]") {
  const std::string grey = bytes({0, 100, 200, 255, 7, 9});
  const DecodedImage g =
      decode_png(make_png(3, 2, 8, PNG_COLOR_TYPE_GRAY, grey), "g", ImageMode::kNative);
  CHECK((g.width == 3 && g.height == 2 && g.channels == 1));
  CHECK(g.pixels == as_pixels(grey));

  const std::string rgb = bytes({255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30});
  const DecodedImage c =
      decode_png(make_png(2, 2, 8, PNG_COLOR_TYPE_RGB, rgb), "c", ImageMode::kNative);
  CHECK(c.channels == 3);
  CHECK(c.pixels == as_pixels(rgb));
  // Grey mode: libpng's luma with OpenCV's weights (0.299, 0.587, 0.114).
  const DecodedImage cg =
      decode_png(make_png(2, 2, 8, PNG_COLOR_TYPE_RGB, rgb), "c", ImageMode::kGrey);
  REQUIRE(cg.channels == 1);
  CHECK(cg.pixels[0] == 76);
  CHECK(cg.pixels[1] == 149);  // libpng's 15-bit fixed point: 19235 * 255 >> 15
  CHECK(cg.pixels[2] == 29);

  const std::string rgba = bytes({1, 2, 3, 4, 250, 251, 252, 0, 9, 8, 7, 128, 0, 0, 0, 255});
  const DecodedImage a =
      decode_png(make_png(2, 2, 8, PNG_COLOR_TYPE_RGBA, rgba), "a", ImageMode::kNative);
  CHECK(a.channels == 4);
  CHECK(a.pixels == as_pixels(rgba));

  // Grey with alpha becomes RGBA; in grey mode the alpha is dropped.
  const std::string ga = bytes({10, 255, 200, 0});
  const DecodedImage la =
      decode_png(make_png(2, 1, 8, PNG_COLOR_TYPE_GRAY_ALPHA, ga), "ga", ImageMode::kNative);
  CHECK(la.pixels == std::vector<std::uint8_t>{10, 10, 10, 255, 200, 200, 200, 0});
  CHECK(
      decode_png(make_png(2, 1, 8, PNG_COLOR_TYPE_GRAY_ALPHA, ga), "ga", ImageMode::kGrey).pixels ==
      std::vector<std::uint8_t>{10, 200});
}

TEST_CASE("png decoder: 16-bit PNG samples are rounded to v / 257, or keep their high byte",
          "[formats][png]") {
  // 0x0000, 0x8080 = 128 * 257, 0x8100 = 33024 (128.498 * 257: 128), 0xFFFF
  const std::string wide = bytes({0x00, 0x00, 0x80, 0x80, 0x81, 0x00, 0xFF, 0xFF});
  const std::string png = make_png(4, 1, 16, PNG_COLOR_TYPE_GRAY, wide);
  CHECK(decode_png(png, "w", ImageMode::kNative).pixels ==
        std::vector<std::uint8_t>{0, 128, 128, 255});
  CHECK(decode_png(png, "w", ImageMode::kGrey).pixels ==
        std::vector<std::uint8_t>{0, 0x80, 0x81, 255});
  const std::string rgb16 = bytes({0xFF, 0xFF, 0x00, 0x00, 0x40, 0x40});
  const DecodedImage c =
      decode_png(make_png(1, 1, 16, PNG_COLOR_TYPE_RGB, rgb16), "w", ImageMode::kNative);
  CHECK(c.pixels == std::vector<std::uint8_t>{255, 0, 64});
}

TEST_CASE("png decoder: palette PNG, with and without transparency, and 1, 2, 4-bit grey",
          "[formats][png]") {
  const std::vector<png_color> palette = {{255, 0, 0}, {0, 0, 255}, {255, 255, 255}};
  const std::string indices = bytes({0, 1, 2, 1});
  const DecodedImage rgb = decode_png(make_png(4, 1, 8, PNG_COLOR_TYPE_PALETTE, indices, palette),
                                      "p", ImageMode::kNative);
  CHECK(rgb.channels == 3);
  CHECK(rgb.pixels == std::vector<std::uint8_t>{255, 0, 0, 0, 0, 255, 255, 255, 255, 0, 0, 255});
  const DecodedImage rgba =
      decode_png(make_png(4, 1, 8, PNG_COLOR_TYPE_PALETTE, indices, palette, {255, 0}), "p",
                 ImageMode::kNative);
  CHECK(rgba.channels == 4);
  CHECK(rgba.pixels ==
        std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 0, 255, 255, 255, 255, 0, 0, 255, 0});
  const DecodedImage grey = decode_png(make_png(4, 1, 8, PNG_COLOR_TYPE_PALETTE, indices, palette),
                                       "p", ImageMode::kGrey);
  CHECK(grey.pixels == std::vector<std::uint8_t>{76, 29, 255, 29});
  // 1 bit a pixel, 8 pixels in one byte: 10110000.
  const DecodedImage bits =
      decode_png(make_png(4, 1, 1, PNG_COLOR_TYPE_GRAY, bytes({0xB0})), "b", ImageMode::kGrey);
  CHECK(bits.pixels == std::vector<std::uint8_t>{255, 0, 255, 255});
  // 2 bits: 00 01 10 11 -> 0, 85, 170, 255; 4 bits: 0x0F -> 0, 255.
  CHECK(decode_png(make_png(4, 1, 2, PNG_COLOR_TYPE_GRAY, bytes({0x1B})), "b", ImageMode::kNative)
            .pixels == std::vector<std::uint8_t>{0, 85, 170, 255});
  CHECK(decode_png(make_png(2, 1, 4, PNG_COLOR_TYPE_GRAY, bytes({0x0F})), "b", ImageMode::kNative)
            .pixels == std::vector<std::uint8_t>{0, 255});
}

TEST_CASE("png decoder: an RGB colour key (tRNS) becomes alpha 0, other colours opaque",
          "[formats][png]") {
  png_color_16 key{};
  key.red = 10, key.green = 20, key.blue = 30;
  const std::string rgb = bytes({10, 20, 30, 10, 20, 31});
  const DecodedImage image =
      decode_png(make_png(2, 1, 8, PNG_COLOR_TYPE_RGB, rgb, {}, {}, &key), "k", ImageMode::kNative);
  REQUIRE(image.channels == 4);
  CHECK(image.pixels == std::vector<std::uint8_t>{10, 20, 30, 0, 10, 20, 31, 255});
}

TEST_CASE("png decoder: random images decode exactly, interlaced or not", "[formats][png]") {
  std::mt19937 rng(25);
  std::uniform_int_distribution<int> size(1, 40), sample(0, 255);
  const std::pair<int, int> types[] = {
      {PNG_COLOR_TYPE_GRAY, 1}, {PNG_COLOR_TYPE_RGB, 3}, {PNG_COLOR_TYPE_RGBA, 4}};
  for (int round = 0; round < 12; ++round) {
    for (const auto& [colour, channels] : types) {
      const int w = size(rng), h = size(rng);
      std::string samples;
      for (int i = 0; i < w * h * channels; ++i) samples += static_cast<char>(sample(rng));
      for (const bool interlaced : {false, true}) {
        INFO("round " << round << ", " << w << " x " << h << " x " << channels
                      << (interlaced ? ", interlaced" : ""));
        const DecodedImage image =
            decode_png(make_png(w, h, 8, colour, samples, {}, {}, nullptr, interlaced), "r",
                       ImageMode::kNative);
        CHECK((image.width == w && image.height == h && image.channels == channels));
        CHECK(image.pixels == as_pixels(samples));
      }
    }
  }
}

TEST_CASE("png decoder: corrupt, truncated and oversized files are FormatErrors naming the file",
          "[formats][png]") {
  const std::string png = make_png(3, 2, 8, PNG_COLOR_TYPE_GRAY, bytes({0, 1, 2, 3, 4, 5}));
  CHECK_THAT(error_of(png.substr(0, png.size() / 2)), Contains("pic.png: cannot decode image ("));
  CHECK_THAT(error_of(png.substr(0, 8)), Contains("pic.png: cannot decode image (file truncated)"));
  std::string bad_crc = png;
  bad_crc[29] ^= 1;  // inside IHDR: its CRC no longer matches
  CHECK_THAT(error_of(bad_crc), Contains("pic.png: cannot decode image ("));
  CHECK_THAT(error_of("\x89PNG\r\n\x1a\nnot chunks"), Contains("pic.png: cannot decode image ("));
  // 40000 x 40000 is over kMaxDecodedPixels (2^30): refused after the header, before the pixels.
  const auto be32 = [](unsigned v) {
    return bytes({static_cast<int>(v >> 24 & 255), static_cast<int>(v >> 16 & 255),
                  static_cast<int>(v >> 8 & 255), static_cast<int>(v & 255)});
  };
  const auto chunk = [&](const std::string& type_and_data) {
    return be32(static_cast<unsigned>(type_and_data.size() - 4)) + type_and_data +
           be32(static_cast<unsigned>(crc32(0, reinterpret_cast<const Bytef*>(type_and_data.data()),
                                            type_and_data.size())));
  };
  // The header and the start of the pixel data, which libpng reads up to before the check.
  const std::string huge = std::string("\x89PNG\r\n\x1a\n", 8) +
                           chunk("IHDR" + be32(40000) + be32(40000) + bytes({8, 0, 0, 0, 0})) +
                           chunk("IDAT" + bytes({0x78, 0x01}));
  CHECK_THAT(error_of(huge),
             Contains("pic.png: image of 40000 by 40000 pixels is too large to decode"));
}
