// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// An 8-bit single-channel image in memory, the interface between image decoders and tracing.
#include <cstdint>
#include <vector>

namespace morphkit {

/// width by height grey levels (0 black .. 255 white), row-major from the top-left pixel:
/// pixel (x, y) is pixels[y * width + x], x to the right, y downwards.
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< width * height values
};

}  // namespace morphkit
