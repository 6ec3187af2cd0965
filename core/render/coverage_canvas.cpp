// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/coverage_canvas.h"

#include "core/errors.h"

namespace morphkit {

CoverageCanvas::CoverageCanvas(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw InvalidInput("CoverageCanvas: picture size must be in 1..16384");
  }
  mask_.assign(static_cast<std::size_t>(width) * height, 0);
  accum_.assign(mask_.size(), {0, 0, 0, 0});
}

void CoverageCanvas::clear() {
  std::fill(mask_.begin(), mask_.end(), 0);
  std::fill(accum_.begin(), accum_.end(), std::array<std::uint16_t, 4>{0, 0, 0, 0});
}

bool CoverageCanvas::snap(const double p[2], std::int64_t q[2]) {
  constexpr double kLimit = 1 << 20;  // far outside any picture, keeps products in 64 bits
  for (int i = 0; i < 2; ++i) {
    if (!std::isfinite(p[i])) return false;
    q[i] = static_cast<std::int64_t>(std::lround(std::clamp(p[i], -kLimit, kLimit) * 256.0));
  }
  return true;
}

void CoverageCanvas::resolve(RgbaImage& out) const {
  out.width = width_, out.height = height_;
  out.pixels.resize(4 * mask_.size());
  for (std::size_t i = 0; i < mask_.size(); ++i) {
    const std::array<std::uint16_t, 4>& s = accum_[i];
    std::uint8_t* p = &out.pixels[4 * i];
    if (s[3] == 0) {
      p[0] = p[1] = p[2] = p[3] = 0;
      continue;
    }
    if (s[3] == 16 * 255) {  // opaque and fully covered: the common case, no division
      for (int q = 0; q < 3; ++q) p[q] = static_cast<std::uint8_t>((s[q] + 8u) >> 4);
      p[3] = 255;
      continue;
    }
    for (int q = 0; q < 3; ++q) {
      p[q] = static_cast<std::uint8_t>(std::min<unsigned>(255, (s[q] * 255u + s[3] / 2) / s[3]));
    }
    p[3] = static_cast<std::uint8_t>((s[3] + 8) / 16);
  }
}

void CoverageCanvas::resolve(RgbaImage& out, Rgba8 background) const {
  out.width = width_, out.height = height_;
  out.pixels.resize(4 * mask_.size());
  const unsigned bg[3] = {background.r, background.g, background.b};
  for (std::size_t i = 0; i < mask_.size(); ++i) {
    const std::array<std::uint16_t, 4>& s = accum_[i];
    std::uint8_t* p = &out.pixels[4 * i];
    const unsigned rest = 16u * 255u - s[3];  // 255 * uncovered fraction, times 16
    for (int q = 0; q < 3; ++q) {
      const unsigned v = (s[q] * 255u + rest * bg[q] + 16u * 255u / 2) / (16u * 255u);
      p[q] = static_cast<std::uint8_t>(std::min(255u, v));
    }
    p[3] = 255;
  }
}

}  // namespace morphkit
