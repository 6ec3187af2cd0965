// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/geometry/vec2.h"

namespace morphkit {

/// Euclidean distance from p to the closed segment ab, |p - closest_point_on_segment(p, a, b)|;
/// |p - a| when a == b.
double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace morphkit
