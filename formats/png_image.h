// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// RGBA images as files: textures in (PNG, JPEG, GIF, BMP, PNM: decode_image()), PNG out.
#include <string>

#include "core/render/rgba_image.h"

namespace morphkit {

/// Reads an image as 8-bit RGBA: grey becomes R = G = B, a missing alpha channel 255, 16-bit
/// channels are scaled to 8 bits (ImageMode::kNative). GIF: the first frame, grey levels.
/// @throws FormatError if the file is missing, unreadable or cannot be decoded.
RgbaImage read_rgba_image(const std::string& path);

/// The PNG bytes of `image` (colour type 6, RGBA, 8 bits). `compression` is zlib's level 0..9:
/// 1 (default) is fast and a little larger; the pixels are the same at every level.
/// Deterministic: the same image gives the same bytes.
/// @throws InvalidInput for an empty image or a level outside 0..9.
std::string encode_png(const RgbaImage& image, int compression = 1);

/// encode_png() written atomically to `path` ("-" is stdout).
/// @throws OutputError if it cannot be written.
void write_png(const std::string& path, const RgbaImage& image, int compression = 1);

}  // namespace morphkit
