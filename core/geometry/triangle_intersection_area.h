// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>

#include "core/geometry/vec2.h"

namespace morphkit {

/// Area of the intersection of two counter-clockwise triangles a and b (Sutherland-Hodgman: a
/// clipped by the three edges of b), >= 0 up to rounding; 0 when they are disjoint or only touch.
/// Clockwise input gives meaningless results (the caller orients first).
double triangle_intersection_area(const std::array<Vec2, 3>& a, const std::array<Vec2, 3>& b);

}  // namespace morphkit
