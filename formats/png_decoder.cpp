// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/png_decoder.h"

#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstring>

#include "formats/format_error.h"

namespace morphkit {
namespace {

// The file in memory and libpng's error message, reached from libpng's callbacks.
struct Source {
  const std::string* bytes = nullptr;
  std::size_t at = 0;
  std::string error;
};

void read_bytes(png_structp png, png_bytep out, png_size_t length) {
  auto* source = static_cast<Source*>(png_get_io_ptr(png));
  if (source->bytes->size() - source->at < length) png_error(png, "file truncated");
  std::memcpy(out, source->bytes->data() + source->at, length);
  source->at += length;
}

[[noreturn]] void raise_error(png_structp png, png_const_charp message) {
  static_cast<Source*>(png_get_error_ptr(png))->error = message;
  std::longjmp(png_jmpbuf(png), 1);
}

void ignore_warning(png_structp, png_const_charp) {}

// libpng's read struct, destroyed on every path (also after a longjmp out of libpng).
struct PngReader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  explicit PngReader(Source* source) {
    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, source, raise_error, ignore_warning);
    if (png != nullptr) info = png_create_info_struct(png);
  }
  ~PngReader() { png_destroy_read_struct(&png, &info, nullptr); }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;
};

}  // namespace

DecodedImage decode_png(const std::string& bytes, const std::string& name, ImageMode mode) {
  Source source;
  source.bytes = &bytes;
  PngReader reader(&source);
  if (reader.info == nullptr) throw FormatError(name, "cannot decode image (out of memory)");
  DecodedImage image;
  std::vector<png_bytep> rows;
  std::vector<std::uint8_t> wide;  // 16-bit samples before scaling (ImageMode::kNative)
  volatile bool over_limit = false;
  if (setjmp(png_jmpbuf(reader.png)) != 0) {
    throw FormatError(name, over_limit ? "image of " + std::to_string(image.width) + " by " +
                                             std::to_string(image.height) +
                                             " pixels is too large to decode"
                                       : "cannot decode image (" + source.error + ")");
  }
  png_structp png = reader.png;
  png_infop info = reader.info;
  png_set_read_fn(png, &source, read_bytes);
  png_read_info(png, info);
  png_uint_32 width = 0, height = 0;
  int depth = 0, colour = 0;
  png_get_IHDR(png, info, &width, &height, &depth, &colour, nullptr, nullptr, nullptr);
  image.width = static_cast<int>(width), image.height = static_cast<int>(height);
  if (static_cast<long long>(width) * height > kMaxDecodedPixels) {
    over_limit = true;
    png_error(png, "too large");
  }
  const bool transparency = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
  // The channels OpenCV's PngDecoder::readHeader chose, and the transformations of its readData.
  if (mode == ImageMode::kGrey) {
    image.channels = 1;
  } else if (colour == PNG_COLOR_TYPE_RGB || colour == PNG_COLOR_TYPE_PALETTE) {
    image.channels = transparency ? 4 : 3;
  } else if (colour == PNG_COLOR_TYPE_GRAY_ALPHA || colour == PNG_COLOR_TYPE_RGB_ALPHA) {
    image.channels = 4;
  } else {
    image.channels = 1;
  }
  const bool sixteen = depth == 16 && mode == ImageMode::kNative;
  if (depth == 16 && !sixteen) png_set_strip_16(png);
  if (image.channels < 4) {
    png_set_strip_alpha(png);
  } else {
    png_set_tRNS_to_alpha(png);
  }
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((colour & PNG_COLOR_MASK_COLOR) == 0 && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (image.channels > 1 && (colour & PNG_COLOR_MASK_COLOR) == 0) {
    png_set_gray_to_rgb(png);
  } else if (image.channels == 1) {
    png_set_rgb_to_gray(png, PNG_ERROR_ACTION_NONE, 0.299, 0.587);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const std::size_t row = static_cast<std::size_t>(width) * image.channels * (sixteen ? 2 : 1);
  if (png_get_rowbytes(png, info) != row) png_error(png, "unexpected row size");
  image.pixels.resize(static_cast<std::size_t>(width) * height * image.channels);
  std::uint8_t* out = image.pixels.data();
  if (sixteen) {
    wide.resize(row * height);
    out = wide.data();
  }
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = out + y * row;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  if (sixteen) {  // big-endian samples, rounded to v / 257 as cv::Mat::convertTo did
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      const unsigned v = static_cast<unsigned>(wide[2 * i]) << 8 | wide[2 * i + 1];
      image.pixels[i] = static_cast<std::uint8_t>((2 * v + 257) / 514);
    }
  }
  return image;
}

}  // namespace morphkit
