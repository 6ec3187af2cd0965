// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "formats/decoded_image.h"

namespace morphkit {

/// Decodes a Netpbm file: PBM (P1, P4), PGM (P2, P5) and PPM (P3, P6), ASCII or binary, maxval
/// 1..65535 (two bytes a sample, big-endian, above 255). Samples are scaled to 0..255 by
/// v * 255 / maxval (rounded down); PBM's 1 is black. PGM and PBM give 1 channel, PPM 3 (RGB), or
/// its luma (rgb_to_grey) with ImageMode::kGrey. Bytes after the last row are ignored.
/// @param bytes  the whole file. @param name  file name used in error messages.
/// @throws FormatError for a malformed header, a sample above maxval, truncated data, or an image
///   over kMaxDecodedPixels.
DecodedImage decode_pnm(const std::string& bytes, const std::string& name, ImageMode mode);

}  // namespace morphkit
