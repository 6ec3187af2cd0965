// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/png_encoder.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <vector>

#include "core/errors.h"

namespace morphkit {
namespace {

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))
      ->append(reinterpret_cast<const char*>(data), length);
}

void flush_nothing(png_structp) {}

[[noreturn]] void raise_error(png_structp png, png_const_charp) {
  std::longjmp(png_jmpbuf(png), 1);
}

void ignore_warning(png_structp, png_const_charp) {}

// libpng's write struct, destroyed on every path (also after a longjmp out of libpng).
struct PngWriter {
  png_structp png = nullptr;
  png_infop info = nullptr;
  PngWriter() {
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, raise_error, ignore_warning);
    if (png != nullptr) info = png_create_info_struct(png);
  }
  ~PngWriter() { png_destroy_write_struct(&png, &info); }
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;
};

}  // namespace

std::string encode_png_pixels(const PngPixels& p, int compression) {
  if (p.data == nullptr || p.width < 1 || p.height < 1) {
    throw InvalidInput("encode_png_pixels: empty image");
  }
  if (p.channels != 1 && p.channels != 3 && p.channels != 4) {
    throw InvalidInput("encode_png_pixels: channels must be 1, 3 or 4");
  }
  if (p.stride < static_cast<std::size_t>(p.width) * p.channels) {
    throw InvalidInput("encode_png_pixels: stride shorter than a row");
  }
  if (compression < -1 || compression > 9) {
    throw InvalidInput("encode_png_pixels: level must be -1..9");
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(p.height));
  for (int y = 0; y < p.height; ++y) {
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(p.data + y * p.stride);
  }
  std::string out;
  PngWriter writer;
  if (writer.info == nullptr) throw InvalidInput("encode_png_pixels: out of memory");
  if (setjmp(png_jmpbuf(writer.png)) != 0) {
    throw InvalidInput("encode_png_pixels: libpng could not encode the image");
  }
  png_set_write_fn(writer.png, &out, append_bytes, flush_nothing);
  // The calls, and their order, of OpenCV 4.6's PngEncoder::write, so the bytes stay the same.
  if (compression >= 0) {
    png_set_compression_level(writer.png, compression);
  } else {
    png_set_filter(writer.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_set_compression_level(writer.png, Z_BEST_SPEED);
  }
  png_set_compression_strategy(writer.png, Z_RLE);
  const int colour = p.channels == 1   ? PNG_COLOR_TYPE_GRAY
                     : p.channels == 3 ? PNG_COLOR_TYPE_RGB
                                       : PNG_COLOR_TYPE_RGBA;
  png_set_IHDR(writer.png, writer.info, static_cast<png_uint_32>(p.width),
               static_cast<png_uint_32>(p.height), 8, colour, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(writer.png, writer.info);
  if (p.bgr) png_set_bgr(writer.png);
  png_write_image(writer.png, rows.data());
  png_write_end(writer.png, writer.info);
  return out;
}

}  // namespace morphkit
