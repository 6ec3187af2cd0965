// SPDX-License-Identifier: GPL-3.0-or-later
// The image readers that replaced OpenCV's imgcodecs (issue 27): PNG of every colour type and
// depth, JPEG, BMP and PNM, in both modes, and their errors. The test files are written here with
// libpng and libjpeg-turbo themselves.
#include "formats/image_decoder.h"

#include <png.h>

#include <cstddef>
#include <cstdio>
// clang-format off
#include <jpeglib.h>
// clang-format on

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>

#include "formats/format_test_support.h"
#include "formats/png_image.h"
#include "formats/read_polygon.h"
#include "formats/silhouette.h"

using namespace morphkit;
using Catch::Contains;

namespace {

void append(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<char*>(data), n);
}

// A PNG written by libpng: `samples` holds width * height * channels samples of `depth` bits
// (16-bit ones as two big-endian bytes); colour is a PNG_COLOR_TYPE_*; palette and tRNS optional.
std::string make_png(int width, int height, int depth, int colour, const std::string& samples,
                     const std::vector<png_color>& palette = {},
                     const std::vector<png_byte>& alpha = {}) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_set_write_fn(png, &out, append, nullptr);
  png_set_IHDR(png, info, width, height, depth, colour, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!palette.empty()) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  if (!alpha.empty()) {
    png_set_tRNS(png, info, alpha.data(), static_cast<int>(alpha.size()), nullptr);
  }
  png_write_info(png, info);
  const std::size_t row = samples.size() / height;
  for (int y = 0; y < height; ++y) {
    png_write_row(png, reinterpret_cast<png_const_bytep>(samples.data() + y * row));
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

// A JPEG written by libjpeg-turbo at quality 95 from 8-bit grey (1) or RGB (3) samples.
std::string make_jpeg(int width, int height, int channels, const std::string& samples) {
  jpeg_compress_struct cinfo;
  jpeg_error_mgr error;
  cinfo.err = jpeg_std_error(&error);
  jpeg_create_compress(&cinfo);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&cinfo, &buffer, &size);
  cinfo.image_width = width, cinfo.image_height = height, cinfo.input_components = channels;
  cinfo.in_color_space = channels == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, 95, TRUE);
  jpeg_start_compress(&cinfo, TRUE);
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = reinterpret_cast<JSAMPROW>(
        const_cast<char*>(samples.data() + cinfo.next_scanline * width * channels));
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  std::string out(reinterpret_cast<char*>(buffer), size);
  std::free(buffer);
  return out;
}

std::string bytes(std::initializer_list<int> values) {
  std::string s;
  for (const int v : values) s += static_cast<char>(v);
  return s;
}

std::string error_of(const std::string& file, ImageMode mode = ImageMode::kNative) {
  return test::format_error_message([&] { decode_image(file, "pic.img", mode); });
}

}  // namespace

TEST_CASE("image decoder: grey, RGB and RGBA PNG round trips", "[formats][png]") {
  const std::string grey = bytes({0, 100, 200, 255, 7, 9});
  DecodedImage g =
      decode_image(make_png(3, 2, 8, PNG_COLOR_TYPE_GRAY, grey), "g", ImageMode::kNative);
  CHECK((g.width == 3 && g.height == 2 && g.channels == 1));
  CHECK(g.pixels == std::vector<std::uint8_t>(grey.begin(), grey.end()));

  const std::string rgb = bytes({255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30});
  DecodedImage c =
      decode_image(make_png(2, 2, 8, PNG_COLOR_TYPE_RGB, rgb), "c", ImageMode::kNative);
  CHECK(c.channels == 3);
  CHECK(c.pixels == std::vector<std::uint8_t>(rgb.begin(), rgb.end()));
  // Grey mode: libpng's luma with OpenCV's weights (0.299, 0.587, 0.114).
  DecodedImage cg = decode_image(make_png(2, 2, 8, PNG_COLOR_TYPE_RGB, rgb), "c", ImageMode::kGrey);
  REQUIRE(cg.channels == 1);
  CHECK(cg.pixels[0] == 76);
  CHECK(cg.pixels[1] == 149);  // libpng's 15-bit fixed point: 19235 * 255 >> 15
  CHECK(cg.pixels[2] == 29);

  // RGBA through the texture reader and back through encode_png: the same pixels.
  const std::string rgba = bytes({1, 2, 3, 4, 250, 251, 252, 0, 9, 8, 7, 128, 0, 0, 0, 255});
  test::ScratchDir dir;
  test::write_file(dir.path("a.png"), make_png(2, 2, 8, PNG_COLOR_TYPE_RGBA, rgba));
  const RgbaImage texture = read_rgba_image(dir.path("a.png"));
  CHECK(texture.pixels == std::vector<std::uint8_t>(rgba.begin(), rgba.end()));
  const DecodedImage again = decode_image(encode_png(texture), "b", ImageMode::kNative);
  CHECK(again.channels == 4);
  CHECK(again.pixels == texture.pixels);

  // Grey with alpha becomes RGBA; in grey mode the alpha is dropped.
  const std::string ga = bytes({10, 255, 200, 0});
  const DecodedImage la =
      decode_image(make_png(2, 1, 8, PNG_COLOR_TYPE_GRAY_ALPHA, ga), "ga", ImageMode::kNative);
  CHECK(la.pixels == std::vector<std::uint8_t>{10, 10, 10, 255, 200, 200, 200, 0});
  CHECK(decode_image(make_png(2, 1, 8, PNG_COLOR_TYPE_GRAY_ALPHA, ga), "ga", ImageMode::kGrey)
            .pixels == std::vector<std::uint8_t>{10, 200});
}

TEST_CASE("image decoder: 16-bit PNG samples are rounded to v / 257, or keep their high byte",
          "[formats][png]") {
  // 0x0000, 0x8080 = 128 * 257, 0x8100 = 33024 (128.498 * 257: 128), 0xFFFF
  const std::string wide = bytes({0x00, 0x00, 0x80, 0x80, 0x81, 0x00, 0xFF, 0xFF});
  const std::string png = make_png(4, 1, 16, PNG_COLOR_TYPE_GRAY, wide);
  CHECK(decode_image(png, "w", ImageMode::kNative).pixels ==
        std::vector<std::uint8_t>{0, 128, 128, 255});
  CHECK(decode_image(png, "w", ImageMode::kGrey).pixels ==
        std::vector<std::uint8_t>{0, 0x80, 0x81, 255});
  const std::string rgb16 = bytes({0xFF, 0xFF, 0x00, 0x00, 0x40, 0x40});
  const DecodedImage c =
      decode_image(make_png(1, 1, 16, PNG_COLOR_TYPE_RGB, rgb16), "w", ImageMode::kNative);
  CHECK(c.pixels == std::vector<std::uint8_t>{255, 0, 64});
}

TEST_CASE("image decoder: palette PNG, with and without transparency, and 1-bit grey",
          "[formats][png]") {
  const std::vector<png_color> palette = {{255, 0, 0}, {0, 0, 255}, {255, 255, 255}};
  const std::string indices = bytes({0, 1, 2, 1});
  const DecodedImage rgb = decode_image(make_png(4, 1, 8, PNG_COLOR_TYPE_PALETTE, indices, palette),
                                        "p", ImageMode::kNative);
  CHECK(rgb.channels == 3);
  CHECK(rgb.pixels == std::vector<std::uint8_t>{255, 0, 0, 0, 0, 255, 255, 255, 255, 0, 0, 255});
  const DecodedImage rgba =
      decode_image(make_png(4, 1, 8, PNG_COLOR_TYPE_PALETTE, indices, palette, {255, 0}), "p",
                   ImageMode::kNative);
  CHECK(rgba.channels == 4);
  CHECK(rgba.pixels ==
        std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 0, 255, 255, 255, 255, 0, 0, 255, 0});
  const DecodedImage grey = decode_image(
      make_png(4, 1, 8, PNG_COLOR_TYPE_PALETTE, indices, palette), "p", ImageMode::kGrey);
  CHECK(grey.pixels == std::vector<std::uint8_t>{76, 29, 255, 29});
  // 1 bit a pixel, 8 pixels in one byte: 10110000.
  const DecodedImage bits =
      decode_image(make_png(4, 1, 1, PNG_COLOR_TYPE_GRAY, bytes({0xB0})), "b", ImageMode::kGrey);
  CHECK(bits.pixels == std::vector<std::uint8_t>{255, 0, 255, 255});
}

TEST_CASE("image decoder: JPEG textures and silhouettes are read", "[formats][jpeg]") {
  std::string rgb, grey;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 48; ++x) {
      rgb += static_cast<char>(x * 5), rgb += static_cast<char>(y * 7),
          rgb += static_cast<char>(90);
      grey += static_cast<char>((x - 24) * (x - 24) + (y - 16) * (y - 16) < 100 ? 255 : 0);
    }
  }
  const DecodedImage colour = decode_image(make_jpeg(48, 32, 3, rgb), "c.jpg", ImageMode::kNative);
  REQUIRE((colour.width == 48 && colour.height == 32 && colour.channels == 3));
  int worst = 0;
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    worst = std::max(worst, std::abs(colour.pixels[i] - static_cast<unsigned char>(rgb[i])));
  }
  CHECK(worst <= 12);  // lossy, but close at quality 95
  CHECK(decode_image(make_jpeg(48, 32, 3, rgb), "c.jpg", ImageMode::kGrey).channels == 1);

  test::ScratchDir dir;
  test::write_file(dir.path("t.jpg"), make_jpeg(48, 32, 3, rgb));
  const RgbaImage texture = read_rgba_image(dir.path("t.jpg"));
  CHECK((texture.width == 48 && texture.at(5, 5).a == 255));
  // A white disc on black as a grey JPEG silhouette: traced like the PNG would be.
  test::write_file(dir.path("disc.jpg"), make_jpeg(48, 32, 1, grey));
  const PolygonInput disc = read_polygon(dir.path("disc.jpg"));
  CHECK(disc.kind == "image");
  CHECK(disc.image_width == 48);
  CHECK(disc.polygon.rows() >= 6);
  CHECK(disc.polygon.col(0).minCoeff() >= 12);
  CHECK(disc.polygon.col(0).maxCoeff() <= 36);
}

TEST_CASE("image decoder: PNM and BMP", "[formats]") {
  CHECK(decode_image("P2\n# c\n3 1\n4\n0 2 4\n", "a.pgm", ImageMode::kNative).pixels ==
        std::vector<std::uint8_t>{0, 127, 255});
  CHECK(decode_image("P1\n3 1\n1 0 1", "a.pbm", ImageMode::kNative).pixels ==
        std::vector<std::uint8_t>{0, 255, 0});
  CHECK(decode_image("P6\n1 1\n255\n" + bytes({255, 0, 0}), "a.ppm", ImageMode::kGrey).pixels ==
        std::vector<std::uint8_t>{76});
  CHECK(decode_image("P5\n2 1\n65535\n" + bytes({0xFF, 0xFF, 0x80, 0x00}), "a.pgm",
                     ImageMode::kNative)
            .pixels == std::vector<std::uint8_t>{255, 127});
  // 2 x 2, 24 bits, bottom-up: the first stored row is the bottom one.
  std::string bmp = "BM" + std::string(8, '\0') +
                    bytes({54, 0, 0, 0, 40, 0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, 1, 0, 24, 0}) +
                    std::string(24, '\0');
  bmp += bytes({0, 0, 255, 0, 255, 0, 0, 0}) + bytes({255, 0, 0, 255, 255, 255, 0, 0});
  const DecodedImage b = decode_image(bmp, "a.bmp", ImageMode::kNative);
  REQUIRE(b.channels == 3);
  CHECK(b.pixels == std::vector<std::uint8_t>{0, 0, 255, 255, 255, 255, 255, 0, 0, 0, 255, 0});
}

TEST_CASE("image decoder: bad files are FormatErrors naming the file", "[formats]") {
  CHECK_THAT(error_of(""), Contains("pic.img: cannot decode image (empty file)"));
  CHECK_THAT(error_of("II*\0 a TIFF"), Contains("pic.img: cannot decode image (not a PNG"));
  const std::string png = make_png(3, 2, 8, PNG_COLOR_TYPE_GRAY, bytes({0, 1, 2, 3, 4, 5}));
  CHECK_THAT(error_of(png.substr(0, png.size() / 2)), Contains("pic.img: cannot decode image ("));
  std::string bad_crc = png;
  bad_crc[29] ^= 1;  // inside IHDR: its CRC no longer matches
  CHECK_THAT(error_of(bad_crc, ImageMode::kGrey), Contains("pic.img: cannot decode image ("));
  const std::string jpeg = make_jpeg(16, 16, 1, std::string(256, '\x80'));
  CHECK_THAT(error_of(jpeg.substr(0, 40)), Contains("pic.img: cannot decode image ("));
  CHECK_THAT(error_of("P5\n4 4\n255\nab"),
             Contains("pic.img: cannot decode image (PNM: truncated"));
  CHECK_THAT(error_of("P5\n4 4\n70000\n"), Contains("maxval not in 1..65535"));
  CHECK_THAT(error_of("P2\n2 1\n9\n3 12\n"), Contains("sample above maxval"));
  CHECK_THAT(error_of("BM" + std::string(40, '\0')), Contains("pic.img: cannot decode image (BMP"));
  test::ScratchDir dir;
  test::write_file(dir.path("cut.png"), png.substr(0, 30));
  CHECK_THAT(test::format_error_message([&] { read_rgba_image(dir.path("cut.png")); }),
             Contains(dir.path("cut.png") + ": cannot decode image"));
  CHECK_THAT(test::format_error_message([&] { read_polygon(dir.path("cut.png")); }),
             Contains(dir.path("cut.png") + ": cannot decode image"));
}
