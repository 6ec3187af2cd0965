// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "formats/decoded_image.h"

namespace morphkit {

/// Decodes a JPEG file (baseline or progressive; grey, YCbCr or CMYK) with libjpeg-turbo, with the
/// settings of OpenCV 4.6's JPEG reader, so the pixels are those cv::imdecode gave (ImageMode):
/// libjpeg's colour conversion to grey or RGB, and OpenCV's formula for CMYK. The EXIF
/// orientation is not applied (cv::imdecode applied it to grey reads only). Warnings about corrupt
/// data are not printed; libjpeg decodes what it can, as OpenCV did.
/// @param bytes  the whole file. @param name  file name used in error messages.
/// @throws FormatError for a file libjpeg refuses, or one over kMaxDecodedPixels.
DecodedImage decode_jpeg(const std::string& bytes, const std::string& name, ImageMode mode);

}  // namespace morphkit
