// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/triangle_angles.h"

namespace morphkit {

std::array<double, 3> triangle_angles(const Vec2& a, const Vec2& b, const Vec2& c) {
  return {angle_between(b - a, c - a), angle_between(c - b, a - b), angle_between(a - c, b - c)};
}

}  // namespace morphkit
