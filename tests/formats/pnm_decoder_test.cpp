// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/pnm_decoder.h"

#include <catch2/catch.hpp>
#include <random>

#include "formats/format_test_support.h"
#include "formats/image_test_support.h"

using namespace morphkit;
using Catch::Contains;
using test::bytes;

namespace {

using Pixels = std::vector<std::uint8_t>;

Pixels native(const std::string& pnm) {
  return decode_pnm(pnm, "a.pnm", ImageMode::kNative).pixels;
}

std::string error_of(const std::string& pnm) {
  return test::format_error_message([&] { decode_pnm(pnm, "pic.pnm", ImageMode::kNative); });
}

}  // namespace

TEST_CASE("pnm decoder: ASCII PBM, PGM and PPM, comments anywhere in the header",
          "[formats][pnm]") {
  CHECK(native("P2\n# c\n3 1\n4\n0 2 4\n") == Pixels{0, 127, 255});
  CHECK(native("P1\n3 1\n1 0 1") == Pixels{0, 255, 0});
  CHECK(native("P1\n# digits need no separator\n4 1\n0110") == Pixels{255, 0, 0, 255});
  const DecodedImage ppm =
      decode_pnm("P3 2 1 # size\n255\n255 0 0  0 0 9\n", "a", ImageMode::kNative);
  CHECK((ppm.width == 2 && ppm.height == 1 && ppm.channels == 3));
  CHECK(ppm.pixels == Pixels{255, 0, 0, 0, 0, 9});
}

TEST_CASE("pnm decoder: binary PBM rows are padded to whole bytes", "[formats][pnm]") {
  // 10 x 2: each row two bytes; 1 is black.
  const DecodedImage image =
      decode_pnm("P4\n10 2\n" + bytes({0xAA, 0xC0, 0xFF, 0x00}), "b.pbm", ImageMode::kNative);
  REQUIRE((image.width == 10 && image.height == 2 && image.channels == 1));
  CHECK(image.pixels == Pixels{0, 255, 0, 255, 0, 255, 0, 255, 0,   0,  //
                               0, 0,   0, 0,   0, 0,   0, 0,   255, 255});
}

TEST_CASE("pnm decoder: samples scale by v * 255 / maxval, two bytes above 255", "[formats][pnm]") {
  CHECK(native("P5\n2 1\n65535\n" + bytes({0xFF, 0xFF, 0x80, 0x00})) == Pixels{255, 127});
  CHECK(native("P5\n3 1\n1\n" + bytes({0, 1, 1})) == Pixels{0, 255, 255});
  CHECK(native("P6\n1 1\n1000\n" + bytes({0x03, 0xE8, 0x01, 0xF4, 0x00, 0x00})) ==
        Pixels{255, 127, 0});
  // Grey mode of a PPM: OpenCV's luma; of a PGM: the samples.
  CHECK(decode_pnm("P6\n1 1\n255\n" + bytes({255, 0, 0}), "a", ImageMode::kGrey).pixels ==
        Pixels{76});
  CHECK(decode_pnm("P3\n2 1\n255\n0 255 0 10 10 10\n", "a", ImageMode::kGrey).pixels ==
        Pixels{rgb_to_grey(0, 255, 0), 10});
  CHECK(decode_pnm("P5\n1 1\n255\n" + bytes({77}), "a", ImageMode::kGrey).pixels == Pixels{77});
  // Bytes after the last row are ignored.
  CHECK(native("P5\n1 1\n255\n" + bytes({7}) + "trailing") == Pixels{7});
}

TEST_CASE("pnm decoder: random binary PGM and PPM decode exactly", "[formats][pnm]") {
  std::mt19937 rng(2025);
  std::uniform_int_distribution<int> size(1, 30), sample(0, 255);
  for (int round = 0; round < 20; ++round) {
    const int w = size(rng), h = size(rng), channels = round % 2 ? 3 : 1;
    std::string samples;
    for (int i = 0; i < w * h * channels; ++i) samples += static_cast<char>(sample(rng));
    const std::string file = std::string(channels == 3 ? "P6" : "P5") + "\n" + std::to_string(w) +
                             " " + std::to_string(h) + "\n255\n" + samples;
    const DecodedImage image = decode_pnm(file, "r.pnm", ImageMode::kNative);
    INFO("round " << round);
    CHECK((image.width == w && image.height == h && image.channels == channels));
    CHECK(image.pixels == Pixels(samples.begin(), samples.end()));
  }
}

TEST_CASE("pnm decoder: malformed files are FormatErrors naming the file and the problem",
          "[formats][pnm]") {
  const std::string prefix = "pic.pnm: cannot decode image (";
  CHECK_THAT(error_of("P7\n1 1\n255\n"), Contains(prefix + "not a PNM file)"));
  CHECK_THAT(error_of("P5"), Contains(prefix + "not a PNM file)"));
  CHECK_THAT(error_of("P5\nx 1\n255\n"), Contains(prefix + "PNM: expected a width)"));
  CHECK_THAT(error_of("P5\n1\n"), Contains(prefix + "PNM: expected a height)"));
  CHECK_THAT(error_of("P5\n1 1\n"), Contains(prefix + "PNM: expected a maxval)"));
  CHECK_THAT(error_of("P5\n0 1\n255\n"), Contains(prefix + "PNM: zero width or height)"));
  CHECK_THAT(error_of("P5\n4 4\n70000\n"), Contains("maxval not in 1..65535"));
  CHECK_THAT(error_of("P5\n4 4\n0\n"), Contains("maxval not in 1..65535"));
  CHECK_THAT(error_of("P5\n99999999999 1\n255\n"), Contains(prefix + "PNM: a width too large)"));
  CHECK_THAT(error_of("P2\n2 1\n9\n3 12\n"), Contains(prefix + "PNM: sample above maxval)"));
  CHECK_THAT(error_of("P5\n1 1\n9\n" + bytes({10})), Contains("sample above maxval"));
  CHECK_THAT(error_of("P5\n4 4\n255\nab"), Contains(prefix + "PNM: truncated data)"));
  CHECK_THAT(error_of("P4\n9 2\n" + bytes({0, 0, 0})), Contains(prefix + "PNM: truncated data)"));
  CHECK_THAT(error_of("P5\n1 1\n255"), Contains(prefix + "PNM: no whitespace after the header)"));
  CHECK_THAT(error_of("P1\n2 1\n1 2\n"), Contains(prefix + "PNM: truncated or bad PBM data)"));
  CHECK_THAT(error_of("P2\n2 1\n9\n3\n"), Contains(prefix + "PNM: expected a sample)"));
  CHECK_THAT(error_of("P5\n40000 40000\n255\n"),
             Contains("pic.pnm: image of 40000 by 40000 pixels is too large to decode"));
}
