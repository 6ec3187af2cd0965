// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/bmp_decoder.h"

#include <catch2/catch.hpp>
#include <random>

#include "formats/format_test_support.h"
#include "formats/image_test_support.h"

using namespace morphkit;
using Catch::Contains;
using test::bytes;

namespace {

using Pixels = std::vector<std::uint8_t>;

std::string le(std::uint32_t v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += static_cast<char>(v >> (8 * i) & 255);
  return s;
}

// A Windows bitmap: a BITMAPINFOHEADER of `header` bytes (40 or more; bytes past 40 from
// `header_tail`, e.g. the colour masks of a 56-byte one), then `table` (colour table or masks),
// then `rows` (stored rows, padded by the caller).
std::string bmp(int width, int height, int bpp, const std::string& rows,
                const std::string& table = "", int compression = 0, int colours_used = 0,
                int header = 40, const std::string& header_tail = "") {
  const std::uint32_t offset = 14 + header + static_cast<std::uint32_t>(table.size());
  std::string info = le(header, 4) + le(static_cast<std::uint32_t>(width), 4) +
                     le(static_cast<std::uint32_t>(height), 4) + le(1, 2) + le(bpp, 2) +
                     le(compression, 4) + le(static_cast<std::uint32_t>(rows.size()), 4) +
                     le(2835, 4) + le(2835, 4) + le(colours_used, 4) + le(0, 4);
  info += header_tail;
  info.resize(header, '\0');
  return "BM" + le(offset + static_cast<std::uint32_t>(rows.size()), 4) + le(0, 4) + le(offset, 4) +
         info + table + rows;
}

Pixels native(const std::string& file) {
  return decode_bmp(file, "a.bmp", ImageMode::kNative).pixels;
}

std::string error_of(const std::string& file) {
  return test::format_error_message([&] { decode_bmp(file, "pic.bmp", ImageMode::kNative); });
}

}  // namespace

TEST_CASE("bmp decoder: 24 bits, rows bottom-up or top-down, padded to 4 bytes", "[formats][bmp]") {
  // 2 x 2, bottom-up: the first stored row is the bottom one; B, G, R byte order.
  const std::string rows =
      bytes({0, 0, 255, 0, 255, 0, 0, 0}) + bytes({255, 0, 0, 255, 255, 255, 0, 0});
  const DecodedImage b = decode_bmp(bmp(2, 2, 24, rows), "a.bmp", ImageMode::kNative);
  REQUIRE((b.width == 2 && b.height == 2 && b.channels == 3));
  CHECK(b.pixels == Pixels{0, 0, 255, 255, 255, 255, 255, 0, 0, 0, 255, 0});
  // The same rows top-down (negative height): the first stored row is the top one.
  CHECK(native(bmp(2, -2, 24, rows)) == Pixels{255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255});
  // 3 pixels = 9 bytes, padded to 12.
  const std::string padded = bytes({1, 2, 3, 4, 5, 6, 7, 8, 9, 0xEE, 0xEE, 0xEE});
  CHECK(native(bmp(3, 1, 24, padded)) == Pixels{3, 2, 1, 6, 5, 4, 9, 8, 7});
}

TEST_CASE("bmp decoder: 1, 4 and 8 bits a pixel through the colour table", "[formats][bmp]") {
  // Table entries are B, G, R, 0.
  const std::string table = bytes({0, 0, 255, 0, 255, 0, 0, 0, 0, 255, 0, 0});  // red, blue, green
  CHECK(native(bmp(3, 1, 8, bytes({2, 0, 1, 0}), table, 0, 3)) ==
        Pixels{0, 255, 0, 255, 0, 0, 0, 0, 255});
  CHECK(native(bmp(3, 1, 4, bytes({0x21, 0x00, 0, 0}), table, 0, 3)) ==
        Pixels{0, 255, 0, 0, 0, 255, 255, 0, 0});
  // 1 bit, 10 pixels: 10110000 01000000; colours used 0 means all 2.
  const DecodedImage bits = decode_bmp(bmp(10, 1, 1, bytes({0xB0, 0x40, 0, 0}), table.substr(0, 8)),
                                       "b", ImageMode::kGrey);
  REQUIRE((bits.channels == 1 && bits.width == 10));
  const std::uint8_t r = rgb_to_grey(255, 0, 0), u = rgb_to_grey(0, 0, 255);
  CHECK(bits.pixels == Pixels{u, r, u, u, r, r, r, r, r, u});
}

TEST_CASE("bmp decoder: 16 bits are 5-5-5 shifted up by 3", "[formats][bmp]") {
  // 0x7FFF white, 0x7C00 red, 0x03E0 green, 0x001F blue (little-endian), no padding needed.
  const std::string rows = bytes({0xFF, 0x7F, 0x00, 0x7C, 0xE0, 0x03, 0x1F, 0x00});
  CHECK(native(bmp(4, 1, 16, rows)) == Pixels{248, 248, 248, 248, 0, 0, 0, 248, 0, 0, 0, 248});
}

TEST_CASE("bmp decoder: 32 bits, BI_RGB without alpha and BI_BITFIELDS with 8-bit masks",
          "[formats][bmp]") {
  const std::string pixels = bytes({10, 20, 30, 40, 50, 60, 70, 80});  // bytes B G R X
  const DecodedImage rgb = decode_bmp(bmp(2, 1, 32, pixels), "a", ImageMode::kNative);
  CHECK(rgb.channels == 3);
  CHECK(rgb.pixels == Pixels{30, 20, 10, 70, 60, 50});
  // A 56-byte header with the masks R, G, B, A in it: RGBA.
  const std::string masks = le(0x00FF0000, 4) + le(0x0000FF00, 4) + le(0x000000FF, 4);
  const DecodedImage rgba = decode_bmp(
      bmp(2, 1, 32, pixels, "", 3, 0, 56, masks + le(0xFF000000, 4)), "a", ImageMode::kNative);
  CHECK(rgba.channels == 4);
  CHECK(rgba.pixels == Pixels{30, 20, 10, 40, 70, 60, 50, 80});
  // Masks right after a 40-byte header, red and blue swapped; no alpha mask.
  const std::string swapped = le(0x000000FF, 4) + le(0x0000FF00, 4) + le(0x00FF0000, 4);
  CHECK(native(bmp(2, 1, 32, pixels, swapped, 3)) == Pixels{10, 20, 30, 50, 60, 70});
  CHECK_THAT(error_of(bmp(2, 1, 32, pixels, le(0xF800, 4) + le(0x07E0, 4) + le(0x1F, 4), 3)),
             Contains("pic.bmp: cannot decode image (BMP: colour masks other than 8 bits)"));
}

TEST_CASE("bmp decoder: an OS/2 bitmap with its 12-byte header and 3-byte colour table",
          "[formats][bmp]") {
  std::string table;
  for (int i = 0; i < 256; ++i) table += bytes({i, 255 - i, 7});  // B, G, R
  const std::string header = le(12, 4) + le(2, 2) + le(1, 2) + le(1, 2) + le(8, 2);
  const std::uint32_t offset = 14 + 12 + static_cast<std::uint32_t>(table.size());
  const std::string file =
      "BM" + le(offset + 4, 4) + le(0, 4) + le(offset, 4) + header + table + bytes({0, 200, 0, 0});
  CHECK(native(file) == Pixels{7, 255, 0, 7, 55, 200});
}

TEST_CASE("bmp decoder: random 24-bit images decode exactly, grey mode is their luma",
          "[formats][bmp]") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> size(1, 20), sample(0, 255);
  for (int round = 0; round < 10; ++round) {
    const int w = size(rng), h = size(rng);
    Pixels rgb;
    std::string rows;
    for (int y = 0; y < h; ++y) {  // stored bottom-up, B G R
      std::string row;
      for (int x = 0; x < w; ++x) {
        const int r = sample(rng), g = sample(rng), b = sample(rng);
        row += bytes({b, g, r});
      }
      row.resize((row.size() + 3) / 4 * 4, '\0');
      rows = row + rows;
    }
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::size_t at = static_cast<std::size_t>(h - 1 - y) * ((3 * w + 3) / 4 * 4) + 3 * x;
        for (int c = 2; c >= 0; --c) rgb.push_back(static_cast<unsigned char>(rows[at + c]));
      }
    }
    INFO("round " << round << ": " << w << " x " << h);
    CHECK(native(bmp(w, h, 24, rows)) == rgb);
    const Pixels grey = decode_bmp(bmp(w, h, 24, rows), "a", ImageMode::kGrey).pixels;
    REQUIRE(grey.size() == rgb.size() / 3);
    bool luma = true;
    for (std::size_t i = 0; i < grey.size(); ++i) {
      luma &= grey[i] == rgb_to_grey(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]);
    }
    CHECK(luma);
  }
}

TEST_CASE("bmp decoder: malformed and unsupported files are FormatErrors naming the problem",
          "[formats][bmp]") {
  const std::string prefix = "pic.bmp: cannot decode image (BMP: ";
  const std::string good = bmp(2, 2, 24, std::string(16, '\0'));
  CHECK_THAT(error_of("BM" + std::string(20, '\0')), Contains(prefix + "file too short)"));
  CHECK_THAT(error_of("XX" + good.substr(2)), Contains(prefix + "file too short)"));
  CHECK_THAT(error_of(good.substr(0, 30)), Contains(prefix + "file too short)"));
  std::string header20 = good;
  header20[14] = 20;
  CHECK_THAT(error_of(header20), Contains(prefix + "unknown header size 20)"));
  CHECK_THAT(error_of(bmp(0, 2, 24, "")), Contains(prefix + "zero or negative width or height)"));
  CHECK_THAT(error_of(bmp(-2, 2, 24, "")), Contains(prefix + "zero or negative width or height)"));
  CHECK_THAT(error_of(bmp(2, 0, 24, "")), Contains(prefix + "zero or negative width or height)"));
  CHECK_THAT(error_of(bmp(2, 2, 2, std::string(8, '\0'))), Contains(prefix + "2 bits a pixel)"));
  CHECK_THAT(error_of(bmp(2, 2, 8, std::string(8, '\0'), std::string(1024, '\0'), 1)),
             Contains(prefix + "compression 1 (only uncompressed bitmaps are read)"));
  CHECK_THAT(error_of(bmp(2, 2, 24, std::string(8, '\0'), "", 3)),
             Contains(prefix + "compression 3 (only uncompressed bitmaps are read)"));
  CHECK_THAT(error_of(bmp(2, 1, 8, "", std::string(12, '\0'), 0, 4)),
             Contains(prefix + "truncated colour table)"));
  CHECK_THAT(error_of(good.substr(0, good.size() - 1)), Contains(prefix + "truncated pixel data)"));
  std::string far = good;
  far[10] = '\x7F';  // pixel data offset past the end
  CHECK_THAT(error_of(far), Contains(prefix + "truncated pixel data)"));
  CHECK_THAT(error_of(bmp(40000, 40000, 24, "")),
             Contains("pic.bmp: image of 40000 by 40000 pixels is too large to decode"));
}
