// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/triangle_min_angle.h"

#include <algorithm>

#include "core/geometry/triangle_angles.h"

namespace morphkit {

double triangle_min_angle(const Vec2& a, const Vec2& b, const Vec2& c) {
  const std::array<double, 3> angles = triangle_angles(a, b, c);
  return std::min({angles[0], angles[1], angles[2]});
}

}  // namespace morphkit
