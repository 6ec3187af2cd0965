// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// An RGBA image with premultiplied alpha, sampled bilinearly: the texture of morph-render's
/// mesh path (MorphRenderer) and of its image-space warps (WarpMorph).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/render/rgba_image.h"

namespace morphkit {

struct PremultipliedTexture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> texels;  ///< width * height premultiplied RGBA, rounded, row-major
  float max_u = 0, max_v = 0;        ///< width - 1, height - 1: the clamp of sample positions
  int last_x = 0, last_y = 0;        ///< the largest top-left corner of a 2 x 2 texel block
  int step_x = 0, step_y = 0;        ///< bytes to the right and lower neighbour (0 at size 1)
};

/// Premultiplies `image` (straight alpha) into a texture.
/// @param what  names the image in the error message ("source", "texture").
/// @throws InvalidInput if the image is empty or its pixel count does not match its size.
PremultipliedTexture premultiplied_texture(const RgbaImage& image, const std::string& what);

/// Bilinear sample of `tex` at (u, v) in pixels, pixel centres at integers, clamped to the image;
/// `out` gets premultiplied RGBA in 0..255.
inline __attribute__((always_inline)) void sample_bilinear(const PremultipliedTexture& tex, float u,
                                                           float v, float out[4]) {
  u = std::min(std::max(u, 0.0f), tex.max_u), v = std::min(std::max(v, 0.0f), tex.max_v);
  const int x0 = std::min(static_cast<int>(u), tex.last_x);
  const int y0 = std::min(static_cast<int>(v), tex.last_y);
  const float fx = u - static_cast<float>(x0), fy = v - static_cast<float>(y0);
  const std::uint8_t* p = &tex.texels[4 * (static_cast<std::size_t>(y0) * tex.width + x0)];
  const std::uint8_t* below = p + tex.step_y;
  const float w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  for (int q = 0; q < 4; ++q) {
    out[q] = w00 * p[q] + w10 * p[q + tex.step_x] + w01 * below[q] + w11 * below[q + tex.step_x];
  }
}

}  // namespace morphkit
