// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Helpers for the image tests of tests/formats: PNG and JPEG files written by libpng and
/// libjpeg-turbo themselves, byte strings, the chunks and row filters of a PNG, and pixels of a
/// decoded image.
#include <png.h>
#include <zlib.h>

#include <cstddef>
#include <cstdio>
// clang-format off
#include <jpeglib.h>
// clang-format on

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <string>
#include <vector>

#include "formats/decoded_image.h"
#include "formats/format_test_support.h"
#include "formats/png_decoder.h"

namespace morphkit::test {

inline void append_png_bytes(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<char*>(data), n);
}

/// A PNG written by libpng: `samples` holds width * height * channels samples of `depth` bits
/// (16-bit ones as two big-endian bytes); colour is a PNG_COLOR_TYPE_*; palette, tRNS alpha (for a
/// palette) or a transparent colour key (grey or RGB) optional; Adam7 interlacing on request.
inline std::string make_png(int width, int height, int depth, int colour,
                            const std::string& samples, const std::vector<png_color>& palette = {},
                            const std::vector<png_byte>& alpha = {},
                            const png_color_16* key = nullptr, bool interlaced = false) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_set_write_fn(png, &out, append_png_bytes, nullptr);
  png_set_IHDR(png, info, width, height, depth, colour,
               interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!palette.empty()) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  if (!alpha.empty() || key != nullptr) {
    png_set_tRNS(png, info, alpha.empty() ? nullptr : alpha.data(), static_cast<int>(alpha.size()),
                 key);
  }
  png_write_info(png, info);
  const std::size_t row = samples.size() / height;
  const int passes = png_set_interlace_handling(png);
  for (int pass = 0; pass < passes; ++pass) {
    for (int y = 0; y < height; ++y) {
      png_write_row(png, reinterpret_cast<png_const_bytep>(samples.data() + y * row));
    }
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

/// A JPEG written by libjpeg-turbo at `quality` from 8-bit grey (1), RGB (3) or CMYK (4) samples;
/// progressive on request.
inline std::string make_jpeg(int width, int height, int channels, const std::string& samples,
                             int quality = 95, bool progressive = false) {
  jpeg_compress_struct cinfo;
  jpeg_error_mgr error;
  cinfo.err = jpeg_std_error(&error);
  jpeg_create_compress(&cinfo);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&cinfo, &buffer, &size);
  cinfo.image_width = width, cinfo.image_height = height, cinfo.input_components = channels;
  cinfo.in_color_space = channels == 1 ? JCS_GRAYSCALE : channels == 3 ? JCS_RGB : JCS_CMYK;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, quality, TRUE);
  if (progressive) jpeg_simple_progression(&cinfo);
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

inline std::string bytes(std::initializer_list<int> values) {
  std::string s;
  for (const int v : values) s += static_cast<char>(v);
  return s;
}

inline std::uint32_t be32_at(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(s[at + k]);
  return v;
}

/// The chunk types of a PNG in file order ("IHDR", "IDAT", ..., "IEND").
inline std::vector<std::string> png_chunk_types(const std::string& png) {
  std::vector<std::string> types;
  for (std::size_t at = 8; at + 8 <= png.size(); at += 12 + be32_at(png, at)) {
    types.push_back(png.substr(at + 4, 4));
  }
  return types;
}

/// The filter type byte of every row of a non-interlaced 8-bit PNG (0 none, 1 Sub, 2 Up, ...),
/// from its inflated IDAT data; `row_bytes` is width * channels.
inline std::vector<int> png_row_filters(const std::string& png, std::size_t row_bytes) {
  std::string idat;
  for (std::size_t at = 8; at + 8 <= png.size(); at += 12 + be32_at(png, at)) {
    if (png.compare(at + 4, 4, "IDAT") == 0) idat += png.substr(at + 8, be32_at(png, at));
  }
  const std::size_t height = be32_at(png, 20);
  std::string raw((row_bytes + 1) * height, '\0');
  uLongf size = raw.size();
  if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &size,
                 reinterpret_cast<const Bytef*>(idat.data()), idat.size()) != Z_OK ||
      size != raw.size()) {
    return {};
  }
  std::vector<int> filters;
  for (std::size_t y = 0; y < height; ++y) {
    filters.push_back(static_cast<unsigned char>(raw[y * (row_bytes + 1)]));
  }
  return filters;
}

/// The channels of pixel (x, y) of a decoded image.
inline std::vector<int> pixel(const DecodedImage& image, int x, int y) {
  const std::size_t at =
      static_cast<std::size_t>(image.channels) * (static_cast<std::size_t>(y) * image.width + x);
  return std::vector<int>(image.pixels.begin() + static_cast<long>(at),
                          image.pixels.begin() + static_cast<long>(at) + image.channels);
}

/// The PNG file at `path`, decoded with its own channels.
inline DecodedImage read_png_file(const std::string& path) {
  return decode_png(read_file(path), path, ImageMode::kNative);
}

/// How many pixels (x, y) of the rectangle x0 <= x <= x1, y0 <= y <= y1 (clipped to the image)
/// satisfy `test(channels)`.
template <class Test>
int count_pixels(const DecodedImage& image, int x0, int y0, int x1, int y1, Test test) {
  int n = 0;
  for (int y = std::max(0, y0); y <= std::min(image.height - 1, y1); ++y) {
    for (int x = std::max(0, x0); x <= std::min(image.width - 1, x1); ++x)
      n += test(pixel(image, x, y));
  }
  return n;
}

}  // namespace morphkit::test
