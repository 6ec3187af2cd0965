// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/bgr_png.h"

#include "core/errors.h"
#include "formats/png_encoder.h"

namespace morphkit {

std::string encode_bgr_png(const cv::Mat& picture) {
  if (picture.empty() || picture.depth() != CV_8U || picture.dims != 2) {
    throw InvalidInput("encode_bgr_png: not an 8-bit picture");
  }
  PngPixels pixels;
  pixels.data = picture.data;
  pixels.width = picture.cols, pixels.height = picture.rows;
  pixels.channels = picture.channels();
  pixels.stride = picture.step[0];
  pixels.bgr = true;
  return encode_png_pixels(pixels, -1);
}

}  // namespace morphkit
