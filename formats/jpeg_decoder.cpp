// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/jpeg_decoder.h"

// jpeglib.h needs size_t and FILE declared first.
#include <cstddef>
#include <cstdio>
// clang-format off
#include <jpeglib.h>
// clang-format on

#include <csetjmp>

#include "formats/format_error.h"

namespace morphkit {
namespace {

struct ErrorManager {
  jpeg_error_mgr manager;  // first, so that cinfo->err points at the whole struct
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {};
};

[[noreturn]] void raise_error(j_common_ptr cinfo) {
  auto* error = reinterpret_cast<ErrorManager*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, error->message);
  std::longjmp(error->jump, 1);
}

void ignore_message(j_common_ptr) {}

// OpenCV's icvCvt_CMYK2BGR_8u_C4C3R (its grey reads took the luma of the result).
void cmyk_to_rgb(const std::uint8_t* cmyk, int& r, int& g, int& b) {
  const int k = cmyk[3];
  r = k - ((255 - cmyk[0]) * k >> 8);
  g = k - ((255 - cmyk[1]) * k >> 8);
  b = k - ((255 - cmyk[2]) * k >> 8);
}

}  // namespace

DecodedImage decode_jpeg(const std::string& bytes, const std::string& name, ImageMode mode) {
  jpeg_decompress_struct cinfo;
  ErrorManager error;
  cinfo.err = jpeg_std_error(&error.manager);
  error.manager.error_exit = raise_error;
  error.manager.output_message = ignore_message;
  DecodedImage image;
  std::vector<std::uint8_t> cmyk;
  volatile bool over_limit = false;
  if (setjmp(error.jump) != 0) {
    jpeg_destroy_decompress(&cinfo);
    throw FormatError(
        name, over_limit ? "image of " + std::to_string(image.width) + " by " +
                               std::to_string(image.height) + " pixels is too large to decode"
                         : std::string("cannot decode image (") + error.message + ")");
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()),
               static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&cinfo, TRUE);
  image.width = static_cast<int>(cinfo.image_width);
  image.height = static_cast<int>(cinfo.image_height);
  if (static_cast<long long>(cinfo.image_width) * cinfo.image_height > kMaxDecodedPixels) {
    over_limit = true;
    std::longjmp(error.jump, 1);
  }
  const bool is_cmyk = cinfo.num_components == 4;
  image.channels = mode == ImageMode::kGrey || cinfo.num_components == 1 ? 1 : 3;
  if (is_cmyk) {
    cinfo.out_color_space = JCS_CMYK;
  } else {
    cinfo.out_color_space = image.channels == 1 ? JCS_GRAYSCALE : JCS_RGB;
  }
  jpeg_start_decompress(&cinfo);
  const std::size_t width = cinfo.output_width;
  image.pixels.resize(width * cinfo.output_height * image.channels);
  if (is_cmyk) cmyk.resize(4 * width);
  while (cinfo.output_scanline < cinfo.output_height) {
    std::uint8_t* out = image.pixels.data() + cinfo.output_scanline * width * image.channels;
    JSAMPROW row = is_cmyk ? cmyk.data() : out;
    jpeg_read_scanlines(&cinfo, &row, 1);
    if (!is_cmyk) continue;
    for (std::size_t x = 0; x < width; ++x) {
      int r, g, b;
      cmyk_to_rgb(&cmyk[4 * x], r, g, b);
      if (image.channels == 1) {
        out[x] = rgb_to_grey(r, g, b);
      } else {
        out[3 * x] = static_cast<std::uint8_t>(r);
        out[3 * x + 1] = static_cast<std::uint8_t>(g);
        out[3 * x + 2] = static_cast<std::uint8_t>(b);
      }
    }
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return image;
}

}  // namespace morphkit
