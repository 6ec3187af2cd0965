// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "formats/decoded_image.h"

namespace morphkit {

/// Decodes an image file by its first bytes: PNG (decode_png), JPEG (decode_jpeg), GIF
/// (decode_gif: the first frame, as grey levels in both modes), BMP (decode_bmp) or PNM
/// (decode_pnm). No other format is read (TIFF, WebP, JPEG 2000... were, through OpenCV's
/// imgcodecs, until issue 27): convert them to PNG first.
/// @param bytes  the whole file. @param name  file name used in error messages.
/// @throws FormatError for an empty file, another format, or what the decoder refuses.
DecodedImage decode_image(const std::string& bytes, const std::string& name, ImageMode mode);

}  // namespace morphkit
