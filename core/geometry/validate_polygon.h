// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "core/geometry/polygon.h"

namespace morphkit {

/// Checks that P is a simple polygon usable as a triangulation input.
/// @param[in] P     #P by 2 vertices of a closed polygon, either orientation.
/// @param[in] name  what to call the polygon in messages ("source", a file name, ...).
/// @throws InvalidInput with a one-line message naming the problem: fewer than 3 vertices,
///   a NaN or infinite coordinate (which vertex), a repeated vertex (which two), zero area, or two
///   edges that intersect (which edges, as vertex index pairs).
/// Runs in O(n log n) for typical inputs (sweep over x-sorted edges).
void validate_polygon(const Points2& P, const std::string& name);

}  // namespace morphkit
