// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/geometry/polygon.h"
#include "core/geometry/vec2.h"

namespace morphkit {

/// Area centroid of a simple polygon (either orientation):
/// c = sum_i (p_i + p_{i+1}) cross(p_i, p_{i+1}) / (3 signed_area2(P)).
/// @param P  #P by 2, #P >= 3, simple (non-zero area). @throws InvalidInput for zero area.
Vec2 polygon_centroid(const Points2& P);

}  // namespace morphkit
