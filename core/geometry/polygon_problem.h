// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <optional>
#include <string>

#include "core/geometry/polygon.h"

namespace morphkit {

/// Why P is not a simple polygon usable as a triangulation input, or nullopt if it is: the
/// non-throwing form of validate_polygon() (which throws InvalidInput("<name>: " + problem)).
/// @param[in] P  #P by 2 vertices of a closed polygon, either orientation.
/// @return a one-line problem, checked in this order: fewer than 3 vertices; a NaN or infinite
///   coordinate (which vertex); a repeated vertex (which two, and where); zero area (all vertices
///   collinear); two edges that intersect (which edges, as vertex index pairs "i-j", and a common
///   point). Closed edges: touching at a point or overlapping collinearly counts as intersecting;
///   adjacent edges may share only their common vertex, so an edge folding back over its
///   neighbour is reported. Consecutive collinear vertices are allowed.
/// Exact orientation predicates (Shewchuk's filter with an exact fallback), so the verdict does not
/// depend on rounding. O(n log n): a Shamos-Hoey sweep that stops at the first intersection found.
std::optional<std::string> polygon_problem(const Points2& P);

}  // namespace morphkit
