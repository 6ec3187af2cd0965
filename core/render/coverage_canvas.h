// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Anti-aliased triangle filling on a 4 x 4 supersampled coverage grid, front to back.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/render/rgba_image.h"

namespace morphkit {

/// A picture being filled with triangles, front to back. Every pixel has 16 coverage samples on a
/// regular 4 x 4 grid; a sample belongs to the first triangle drawn that contains it, so nearer
/// triangles must be drawn first (for a painter's far-to-near order, draw in reverse).
///
/// Vertices are snapped to 1/256 pixel and the edge tests are exact integer arithmetic. A sample
/// on an edge belongs to the triangle that contains the sample moved by an infinitesimal step
/// (epsilon^2, epsilon) (simulation of simplicity; the "top-left" rule up to orientation), so
/// triangles that share an edge or a vertex cover every sample on it exactly once: no crack and
/// no doubly blended seam. The colour of a pixel is the sum, over its samples, of the colour of
/// the triangle that owns the sample; each triangle's colour is evaluated once per pixel, at the
/// pixel centre (extrapolated when the centre lies just outside the triangle).
///
/// Coordinates are pixel units of the picture: x right, y down, pixel (c, r) is the square
/// [c, c + 1) x [r, r + 1) with centre (c + 0.5, r + 0.5).
class CoverageCanvas {
public:
  /// @throws InvalidInput unless 1 <= width, height <= 16384.
  CoverageCanvas(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  /// Forgets every triangle drawn.
  void clear();

  /// Fills triangle (p0, p1, p2) (either orientation; degenerate or non-finite ones draw nothing)
  /// on the samples no earlier triangle took. `shade(c, r, rgba)` must write the premultiplied
  /// colour (4 values 0..255, alpha last, colour <= alpha) of pixel (c, r); it is called once for
  /// each pixel where the triangle gains at least one sample.
  template <class Shade>
  void fill_triangle(const double p0[2], const double p1[2], const double p2[2], Shade&& shade);

  /// Samples taken in pixel (c, r), 0..16.
  int coverage(int c, int r) const {
    return popcount16(mask_[static_cast<std::size_t>(r) * width_ + c]);
  }

  /// Set bits of a 16-bit mask (portable: no popcnt instruction needed).
  static int popcount16(std::uint32_t m) {
    m = m - ((m >> 1) & 0x5555u);
    m = (m & 0x3333u) + ((m >> 2) & 0x3333u);
    m = (m + (m >> 4)) & 0x0f0fu;
    return static_cast<int>((m + (m >> 8)) & 0x1fu);
  }

  /// The picture: straight-alpha RGBA, alpha = covered fraction times the colours' alpha; with
  /// `background` (opaque), the picture composited over it.
  void resolve(RgbaImage& out) const;
  void resolve(RgbaImage& out, Rgba8 background) const;

private:
  struct Edge {
    std::int64_t a, b, c;  // E(x, y) = a x + b y + c in 1/256 pixel units, > threshold inside
    std::int64_t threshold;
  };
  static bool snap(const double p[2], std::int64_t q[2]);

  int width_, height_;
  std::vector<std::uint16_t> mask_;                  // taken samples per pixel, bit 4 j + k
  std::vector<std::array<std::uint16_t, 4>> accum_;  // premultiplied RGBA summed over samples
};

template <class Shade>
void CoverageCanvas::fill_triangle(const double p0[2], const double p1[2], const double p2[2],
                                   Shade&& shade) {
  constexpr std::int64_t kUnit = 256, kFirst = 32, kStep = 64;  // samples at 32, 96, 160, 224
  std::int64_t v[3][2];
  if (!snap(p0, v[0]) || !snap(p1, v[1]) || !snap(p2, v[2])) return;
  const std::int64_t area =
      (v[1][0] - v[0][0]) * (v[2][1] - v[0][1]) - (v[1][1] - v[0][1]) * (v[2][0] - v[0][0]);
  if (area == 0) return;
  if (area < 0) std::swap(v[1], v[2]);
  Edge e[3];
  for (int i = 0; i < 3; ++i) {
    const std::int64_t* a = v[i];
    const std::int64_t* b = v[(i + 1) % 3];
    const std::int64_t dx = b[0] - a[0], dy = b[1] - a[1];
    // E(p) = dx (py - ay) - dy (px - ax): positive inside a triangle of positive area here.
    e[i] = {-dy, dx, dy * a[0] - dx * a[1], (dx > 0 || (dx == 0 && dy < 0)) ? -1 : 0};
  }
  const std::int64_t lo_x = std::min({v[0][0], v[1][0], v[2][0]});
  const std::int64_t hi_x = std::max({v[0][0], v[1][0], v[2][0]});
  const std::int64_t lo_y = std::min({v[0][1], v[1][1], v[2][1]});
  const std::int64_t hi_y = std::max({v[0][1], v[1][1], v[2][1]});
  const int c0 = static_cast<int>(std::max<std::int64_t>(0, lo_x / kUnit));
  const int c1 = static_cast<int>(std::min<std::int64_t>(width_ - 1, hi_x / kUnit));
  const int r0 = static_cast<int>(std::max<std::int64_t>(0, lo_y / kUnit));
  const int r1 = static_cast<int>(std::min<std::int64_t>(height_ - 1, hi_y / kUnit));
  if (c0 > c1 || r0 > r1) return;
  std::int64_t lo_off[3], hi_off[3];  // range of E over a pixel's 16 samples, from its first one
  for (int i = 0; i < 3; ++i) {
    const std::int64_t sx = 3 * kStep * e[i].a, sy = 3 * kStep * e[i].b;
    lo_off[i] = std::min<std::int64_t>(0, sx) + std::min<std::int64_t>(0, sy);
    hi_off[i] = std::max<std::int64_t>(0, sx) + std::max<std::int64_t>(0, sy);
  }
  // Per row, the pixels a triangle can touch and those it covers fully form two intervals of
  // columns, solved exactly in integers from each edge's value at column c0 and its slope.
  const auto floor_div = [](std::int64_t a, std::int64_t b) {  // b > 0
    return a >= 0 ? a / b : -((-a + b - 1) / b);
  };
  float colour[4];
  for (int r = r0; r <= r1; ++r) {
    const std::int64_t y = r * kUnit + kFirst;
    std::int64_t row[3];
    for (int i = 0; i < 3; ++i) row[i] = e[i].a * (c0 * kUnit + kFirst) + e[i].b * y + e[i].c;
    // Columns k = c - c0 with g + A k > 0 for every edge, g = row + offset - threshold.
    std::int64_t touch_lo = 0, touch_hi = c1 - c0, full_lo = 0, full_hi = c1 - c0;
    for (int i = 0; i < 3; ++i) {
      const std::int64_t A = e[i].a * kUnit;
      const std::int64_t g[2] = {row[i] + hi_off[i] - e[i].threshold,
                                 row[i] + lo_off[i] - e[i].threshold};
      std::int64_t* lo[2] = {&touch_lo, &full_lo};
      std::int64_t* hi[2] = {&touch_hi, &full_hi};
      for (int w = 0; w < 2; ++w) {
        if (A > 0)
          *lo[w] = std::max(*lo[w], floor_div(-g[w], A) + 1);
        else if (A < 0)
          *hi[w] = std::min(*hi[w], -floor_div(-g[w], -A) - 1);
        else if (g[w] <= 0)
          *lo[w] = 1, *hi[w] = 0;
      }
    }
    std::uint16_t* mask = &mask_[static_cast<std::size_t>(r) * width_];
    std::array<std::uint16_t, 4>* sums = &accum_[static_cast<std::size_t>(r) * width_];
    for (std::int64_t k = touch_lo; k <= touch_hi; ++k) {
      const int c = c0 + static_cast<int>(k);
      std::uint16_t bits;
      if (k >= full_lo && k <= full_hi) {
        bits = 0xffff;
      } else {
        bits = 0;
        std::int64_t f[3];
        for (int i = 0; i < 3; ++i) f[i] = row[i] + e[i].a * kUnit * k;
        for (int j = 0; j < 4; ++j) {
          for (int q = 0; q < 4; ++q) {
            bool inside = true;
            for (int i = 0; i < 3 && inside; ++i) {
              inside = f[i] + kStep * (q * e[i].a + j * e[i].b) > e[i].threshold;
            }
            if (inside) bits |= static_cast<std::uint16_t>(1u << (4 * j + q));
          }
        }
      }
      const std::uint16_t gained = bits & static_cast<std::uint16_t>(~mask[c]);
      if (!gained) continue;
      mask[c] |= gained;
      shade(c, r, colour);
      std::array<std::uint16_t, 4>& sum = sums[c];
      if (gained == 0xffff) {
        for (int q = 0; q < 4; ++q) {
          sum[q] = static_cast<std::uint16_t>(sum[q] + static_cast<int>(16.0f * colour[q] + 0.5f));
        }
        continue;
      }
      const float n = static_cast<float>(popcount16(gained));
      for (int q = 0; q < 4; ++q) {
        sum[q] = static_cast<std::uint16_t>(sum[q] + static_cast<int>(n * colour[q] + 0.5f));
      }
    }
  }
}

}  // namespace morphkit
