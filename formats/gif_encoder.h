// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Animated GIF89a, written by morphkit itself (OpenCV's imgcodecs has no GIF encoder).
#include <string>
#include <vector>

#include "core/render/rgba_image.h"

namespace morphkit {

/// The bytes of a looping GIF89a animation of `frames` (all the same size), each shown for
/// `delay_cs` hundredths of a second. Pixels are composited over the opaque `background` and
/// mapped to one fixed global palette of 252 colours (6 red x 7 green x 6 blue levels: red and
/// blue 0, 51, ..., 255; green 0, 42.5, ..., 255 rounded) with a 4 x 4 ordered (Bayer) dither, so
/// colours on the palette come out exactly; LZW with codes up to 12 bits. Deterministic.
/// @throws InvalidInput for no frame, frames of different sizes, a size above 65535 or
///   delay_cs outside 1..65535.
std::string encode_gif(const std::vector<RgbaImage>& frames, int delay_cs,
                       Rgba8 background = {255, 255, 255, 255});

}  // namespace morphkit
