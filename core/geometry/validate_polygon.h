// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "core/geometry/polygon.h"

namespace morphkit {

/// Checks that P is a simple polygon usable as a triangulation input.
/// @param[in] P     #P by 2 vertices of a closed polygon, either orientation.
/// @param[in] name  what to call the polygon in messages ("source", a file name, ...).
/// @throws InvalidInput with a one-line message `<name>: <problem>`, checked in this order: fewer
///   than 3 vertices; a NaN or infinite coordinate (which vertex); a repeated vertex (which two,
///   and where); zero area (all vertices collinear); two edges that intersect (which edges, as
///   vertex index pairs "i-j", and a common point). Closed edges: touching at a point or
///   overlapping collinearly counts as intersecting; adjacent edges may share only their common
///   vertex, so an edge folding back over its neighbour is reported. Consecutive collinear vertices
///   are allowed.
/// Exact orientation predicates (Shewchuk's filter with an exact fallback), so the verdict does not
/// depend on rounding. O(n log n): a Shamos-Hoey sweep that stops at the first intersection found.
void validate_polygon(const Points2& P, const std::string& name);

}  // namespace morphkit
