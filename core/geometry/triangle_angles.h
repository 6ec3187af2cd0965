// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>

#include "core/geometry/vec2.h"

namespace morphkit {

/// The three corner angles of triangle (a, b, c), radians in [0, pi], at a, b and c in that order:
/// angle_between(b - a, c - a), angle_between(c - b, a - b), angle_between(a - c, b - c).
/// atan2 of |cross| and dot stays accurate for slivers; either orientation gives the same angles.
/// A degenerate triangle gives 0 or pi at each corner (0 at a vertex that coincides with another).
std::array<double, 3> triangle_angles(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace morphkit
