// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/geometry/vec2.h"

namespace morphkit {

/// The point of the closed segment ab nearest to p: a + t (b - a) with
/// t = clamp((p - a) . (b - a) / |b - a|^2, 0, 1); a itself when a == b (no division by 0).
Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace morphkit
