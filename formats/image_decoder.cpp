// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/image_decoder.h"

#include "formats/bmp_decoder.h"
#include "formats/format_error.h"
#include "formats/gif_decoder.h"
#include "formats/jpeg_decoder.h"
#include "formats/png_decoder.h"
#include "formats/pnm_decoder.h"

namespace morphkit {

DecodedImage decode_image(const std::string& bytes, const std::string& name, ImageMode mode) {
  if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return decode_png(bytes, name, mode);
  if (bytes.size() >= 3 && bytes.compare(0, 3, "\xFF\xD8\xFF") == 0) {
    return decode_jpeg(bytes, name, mode);
  }
  if (bytes.compare(0, 4, "GIF8") == 0) {
    GreyImage grey = decode_gif(bytes, name);
    DecodedImage image;
    image.width = grey.width, image.height = grey.height, image.channels = 1;
    image.pixels = std::move(grey.pixels);
    return image;
  }
  if (bytes.compare(0, 2, "BM") == 0) return decode_bmp(bytes, name, mode);
  if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '6') {
    return decode_pnm(bytes, name, mode);
  }
  throw FormatError(name, bytes.empty() ? "cannot decode image (empty file)"
                                        : "cannot decode image (not a PNG, JPEG, GIF, BMP or "
                                          "PNM file)");
}

}  // namespace morphkit
