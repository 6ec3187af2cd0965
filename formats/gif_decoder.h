// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "formats/grey_image.h"

namespace morphkit {

/// Decodes the first frame of a GIF (87a or 89a) into grey levels, because OpenCV's imgcodecs does
/// not read GIF. Handles global and local colour tables, LZW codes of 3..12 bits and interlacing.
/// The result has the logical screen size, grown to hold the frame if it is larger; pixels outside
/// the first frame, transparent pixels and colour indices beyond the table read as 0 (background).
/// Colours become luma (0.299 R + 0.587 G + 0.114 B, rounded), as OpenCV's IMREAD_GRAYSCALE does.
/// @param bytes  the whole file. @param name  file name used in error messages.
/// @throws FormatError for a bad signature, truncated or corrupt data, or no image in the file.
GreyImage decode_gif(const std::string& bytes, const std::string& name);

}  // namespace morphkit
