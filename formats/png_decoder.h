// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "formats/decoded_image.h"

namespace morphkit {

/// Decodes a PNG file with libpng: every colour type (grey, grey with alpha, RGB, RGBA, palette,
/// with or without tRNS transparency), bit depths 1 to 16, interlaced or not. The conversions are
/// libpng's own and the ones OpenCV 4.6's PNG reader asked libpng for, so the pixels are those
/// cv::imdecode gave (ImageMode). libpng's warnings are not printed.
/// @param bytes  the whole file. @param name  file name used in error messages.
/// @throws FormatError for a corrupt or truncated file, or one over kMaxDecodedPixels.
DecodedImage decode_png(const std::string& bytes, const std::string& name, ImageMode mode);

}  // namespace morphkit
