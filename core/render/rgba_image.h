// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// An 8-bit RGBA image in memory: what the renderer draws into and formats/ encodes.
#include <cstdint>
#include <vector>

namespace morphkit {

/// One colour, 8 bits per channel, straight (not premultiplied) alpha; a = 255 is opaque.
struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba8& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
  bool operator!=(const Rgba8& o) const { return !(*this == o); }
};

/// width by height pixels, row-major from the top-left pixel, 4 bytes per pixel in the order
/// R, G, B, A (straight alpha): pixel (x, y) starts at pixels[4 * (y * width + x)].
struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< 4 * width * height bytes

  RgbaImage() = default;
  RgbaImage(int w, int h, Rgba8 fill = {0, 0, 0, 0})
      : width(w), height(h), pixels(4 * static_cast<std::size_t>(w) * h) {
    for (std::size_t i = 0; i < pixels.size(); i += 4) {
      pixels[i] = fill.r, pixels[i + 1] = fill.g, pixels[i + 2] = fill.b, pixels[i + 3] = fill.a;
    }
  }
  Rgba8 at(int x, int y) const {
    const std::uint8_t* p = &pixels[4 * (static_cast<std::size_t>(y) * width + x)];
    return {p[0], p[1], p[2], p[3]};
  }
  void set(int x, int y, Rgba8 c) {
    std::uint8_t* p = &pixels[4 * (static_cast<std::size_t>(y) * width + x)];
    p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a;
  }
};

}  // namespace morphkit
