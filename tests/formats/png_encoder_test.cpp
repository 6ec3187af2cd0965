// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/png_encoder.h"

#include <catch2/catch.hpp>
#include <random>

#include "core/errors.h"
#include "formats/image_test_support.h"
#include "formats/png_decoder.h"

using namespace morphkit;

namespace {

// `height` rows of `width` random pixels, each row followed by `padding` unused bytes.
std::vector<std::uint8_t> random_rows(std::mt19937& rng, int width, int height, int channels,
                                      int padding) {
  std::uniform_int_distribution<int> sample(0, 255);
  std::vector<std::uint8_t> data(static_cast<std::size_t>(width * channels + padding) * height);
  for (auto& v : data) v = static_cast<std::uint8_t>(sample(rng));
  return data;
}

PngPixels pixels_of(const std::vector<std::uint8_t>& data, int width, int height, int channels,
                    int padding, bool bgr = false) {
  PngPixels p;
  p.data = data.data();
  p.width = width, p.height = height, p.channels = channels;
  p.stride = static_cast<std::size_t>(width * channels + padding);
  p.bgr = bgr;
  return p;
}

// The pixels without the row padding, colour bytes swapped to R, G, B when `bgr`.
std::vector<std::uint8_t> expected(const PngPixels& p) {
  std::vector<std::uint8_t> out;
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      const std::uint8_t* q = p.data + y * p.stride + x * p.channels;
      for (int c = 0; c < p.channels; ++c) {
        const bool swap = p.bgr && p.channels >= 3 && c < 3;
        out.push_back(q[swap ? 2 - c : c]);
      }
    }
  }
  return out;
}

}  // namespace

TEST_CASE("png encoder: random pixels round-trip exactly at every level and channel count",
          "[formats][png]") {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> size(1, 33), pad(0, 5);
  for (int level = -1; level <= 9; ++level) {
    for (const int channels : {1, 3, 4}) {
      for (const bool bgr : {false, true}) {
        const int w = size(rng), h = size(rng), padding = pad(rng);
        const std::vector<std::uint8_t> data = random_rows(rng, w, h, channels, padding);
        const PngPixels p = pixels_of(data, w, h, channels, padding, bgr);
        const std::string png = encode_png_pixels(p, level);
        INFO("level " << level << ", " << w << " x " << h << " x " << channels
                      << (bgr ? " BGR" : "") << ", padding " << padding);
        const DecodedImage back = decode_png(png, "p", ImageMode::kNative);
        CHECK((back.width == w && back.height == h && back.channels == channels));
        CHECK(back.pixels == expected(p));
        CHECK(encode_png_pixels(p, level) == png);  // deterministic
      }
    }
  }
}

TEST_CASE(
    "png encoder: 8-bit, not interlaced, no ancillary chunk; the colour type follows the "
    "channels",
    "[formats][png]") {
  const std::vector<std::uint8_t> data(4 * 3 * 2, 100);
  for (const auto& [channels, colour_type] : {std::pair{1, 0}, std::pair{3, 2}, std::pair{4, 6}}) {
    const std::string png = encode_png_pixels(pixels_of(data, 3, 2, channels, 0), 6);
    REQUIRE(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
    CHECK(test::be32_at(png, 16) == 3u);
    CHECK(test::be32_at(png, 20) == 2u);
    CHECK(static_cast<int>(png[24]) == 8);            // bit depth
    CHECK(static_cast<int>(png[25]) == colour_type);  // grey, RGB, RGBA
    CHECK(static_cast<int>(png[28]) == 0);            // not interlaced
    const std::vector<std::string> chunks = test::png_chunk_types(png);
    REQUIRE(chunks.size() >= 3);
    CHECK(chunks.front() == "IHDR");
    CHECK(chunks.back() == "IEND");
    for (std::size_t i = 1; i + 1 < chunks.size(); ++i) CHECK(chunks[i] == "IDAT");
  }
}

TEST_CASE("png encoder: level -1 puts the Sub filter on every row, as cv::imencode did",
          "[formats][png]") {
  std::mt19937 rng(5);
  const std::vector<std::uint8_t> data = random_rows(rng, 20, 9, 3, 0);
  const std::vector<int> filters =
      test::png_row_filters(encode_png_pixels(pixels_of(data, 20, 9, 3, 0), -1), 60);
  CHECK(filters == std::vector<int>(9, 1));
  // Level 0 stores: larger than the pixels; level 9 of a flat picture is far smaller.
  const std::vector<std::uint8_t> flat(64 * 64 * 4, 7);
  const std::size_t stored = encode_png_pixels(pixels_of(flat, 64, 64, 4, 0), 0).size();
  const std::size_t best = encode_png_pixels(pixels_of(flat, 64, 64, 4, 0), 9).size();
  CHECK(stored > flat.size());
  CHECK(best < flat.size() / 20);
}

TEST_CASE("png encoder: a one-pixel image", "[formats][png]") {
  const std::vector<std::uint8_t> one{1, 2, 3, 4};
  const DecodedImage back =
      decode_png(encode_png_pixels(pixels_of(one, 1, 1, 4, 0), 1), "p", ImageMode::kNative);
  CHECK((back.width == 1 && back.height == 1));
  CHECK(back.pixels == one);
}

TEST_CASE("png encoder: bad pixel descriptions and levels are InvalidInput", "[formats][png]") {
  const std::vector<std::uint8_t> data(64, 0);
  const PngPixels good = pixels_of(data, 4, 4, 4, 0);
  CHECK_NOTHROW(encode_png_pixels(good, 1));
  PngPixels p = good;
  p.data = nullptr;
  CHECK_THROWS_WITH(encode_png_pixels(p, 1), "encode_png_pixels: empty image");
  p = good, p.width = 0;
  CHECK_THROWS_AS(encode_png_pixels(p, 1), InvalidInput);
  p = good, p.height = -1;
  CHECK_THROWS_AS(encode_png_pixels(p, 1), InvalidInput);
  p = good, p.channels = 2;
  CHECK_THROWS_WITH(encode_png_pixels(p, 1), "encode_png_pixels: channels must be 1, 3 or 4");
  p = good, p.stride = 15;
  CHECK_THROWS_WITH(encode_png_pixels(p, 1), "encode_png_pixels: stride shorter than a row");
  CHECK_THROWS_WITH(encode_png_pixels(good, -2), "encode_png_pixels: level must be -1..9");
  CHECK_THROWS_AS(encode_png_pixels(good, 10), InvalidInput);
}
