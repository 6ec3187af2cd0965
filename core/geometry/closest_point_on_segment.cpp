// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/closest_point_on_segment.h"

#include <algorithm>

namespace morphkit {

Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return a + t * d;
}

}  // namespace morphkit
