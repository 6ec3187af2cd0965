// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "formats/decoded_image.h"

namespace morphkit {

/// Decodes an uncompressed Windows or OS/2 bitmap: 1, 4 and 8 bits a pixel with a colour table,
/// 16 (5-5-5, each 5 bits shifted up by 3 as OpenCV did), 24 and 32 bits (BI_RGB; 32 bits also
/// BI_BITFIELDS with 8-bit masks, which gives RGBA when the alpha mask is set), rows bottom-up or
/// top-down (negative height). Gives RGB (RGBA) or, with ImageMode::kGrey, its luma (rgb_to_grey).
/// Run-length compressed bitmaps (BI_RLE4, BI_RLE8), JPEG or PNG inside a BMP are refused.
/// @param bytes  the whole file. @param name  file name used in error messages.
/// @throws FormatError for a malformed or truncated file, an unsupported variant, or an image
///   over kMaxDecodedPixels.
DecodedImage decode_bmp(const std::string& bytes, const std::string& name, ImageMode mode);

}  // namespace morphkit
