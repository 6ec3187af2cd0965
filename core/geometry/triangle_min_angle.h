// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/geometry/vec2.h"

namespace morphkit {

/// The smallest corner angle of triangle (a, b, c) in radians, [0, pi / 3]: the minimum of
/// triangle_angles(a, b, c), bit for bit. In degrees, callers multiply by 180 / kPi.
double triangle_min_angle(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace morphkit
