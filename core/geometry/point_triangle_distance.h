// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/geometry/vec2.h"

namespace morphkit {

/// Euclidean distance from p to the closed triangle (a, b, c) of either orientation: 0 inside or
/// on the boundary, else the smallest segment_distance() to its three edges. A degenerate
/// triangle counts as its edges only (every point is "inside" by the sign test, so 0).
double point_triangle_distance(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace morphkit
