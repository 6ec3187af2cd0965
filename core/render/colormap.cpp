// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/colormap.h"

#include <algorithm>
#include <cmath>

namespace morphkit {
namespace {

std::uint8_t channel(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

// Piecewise linear through 5 stops sampled from matplotlib's viridis.
Rgba8 viridis(double s) {
  static constexpr double kStops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double x = std::clamp(s, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(x));
  const double f = x - i;
  double c[3];
  for (int k = 0; k < 3; ++k) c[k] = kStops[i][k] * (1 - f) + kStops[i + 1][k] * f;
  return {channel(c[0]), channel(c[1]), channel(c[2]), 255};
}

}  // namespace

Rgba8 colormap(ColorScale scale, double s) {
  if (std::isnan(s)) return {128, 128, 128, 255};
  if (scale == ColorScale::sequential) return viridis(s);
  if (scale == ColorScale::categorical) {
    static constexpr std::uint8_t kTableau[10][3] = {
        {78, 121, 167}, {242, 142, 43},  {225, 87, 89},   {118, 183, 178}, {89, 161, 79},
        {237, 201, 72}, {176, 122, 161}, {255, 157, 167}, {156, 117, 95},  {186, 176, 172}};
    const long i = std::lround(std::max(0.0, s)) % 10;
    return {kTableau[i][0], kTableau[i][1], kTableau[i][2], 255};
  }
  // Light grey at 0, not white: an unrotated shape stays visible on a white sheet.
  constexpr double kNeutral = 210, kFaded = 255 * 0.15;
  const double a = std::clamp(std::abs(s), 0.0, 1.0);
  const std::uint8_t full = channel(kNeutral + (255 - kNeutral) * a);
  const std::uint8_t fade = channel(kNeutral + (kFaded - kNeutral) * a);
  return s >= 0 ? Rgba8{full, fade, fade, 255} : Rgba8{fade, fade, full, 255};
}

}  // namespace morphkit
