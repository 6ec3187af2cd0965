// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/geometry/vec2.h"

namespace morphkit {

/// Do the closed segments ab and cd share a point? Touching at an end point and collinear overlap
/// count. Exact (orient2d_sign()), so the verdict does not depend on rounding.
/// @param[out] at  when not null and they intersect: one common point (exact when they touch,
///   rounded for a proper crossing).
bool closed_segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d,
                               Vec2* at = nullptr);

}  // namespace morphkit
