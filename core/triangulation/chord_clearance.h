// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/geometry/vec2.h"

namespace morphkit {

/// Smallest distance from the segment p-q to a vertex of `poly` other than skip_a and skip_b, as a
/// fraction of the segment's length: a chord that grazes a vertex leaves a sliver behind.
/// @param[in] poly    any points (the vertices of a polygon)
/// @param[in] p, q    distinct points
/// @param[in] skip_a, skip_b  indices into poly to ignore (the chord's own ends), or -1
/// @return infinity when every vertex is skipped.
double chord_clearance(const std::vector<Vec2>& poly, const Vec2& p, const Vec2& q, int skip_a,
                       int skip_b);

}  // namespace morphkit
