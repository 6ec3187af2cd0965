// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/geometry/vec2.h"
#include "core/triangulation/convex_pair_triangulation.h"

namespace morphkit {

/// Compatible triangulation of any two corresponding simple polygons, by overlaying their own
/// constrained Delaunay triangulations in a common convex domain (Aronov, Seidel and Souvaine
/// 1993): both triangulations are drawn in one convex polygon with the same boundary order, every
/// crossing of a diagonal of one with a diagonal of the other becomes a Steiner point, the convex
/// faces of the overlay are triangulated, and everything is mapped back piecewise affinely. It
/// always succeeds but may add O(n^2) Steiner points, so it is the fallback for sub-polygon pairs
/// that the decomposition cannot split further.
/// @param[in] p, q  #n counter-clockwise simple polygons, vertex i corresponds to vertex i
/// @return triangles over local indices; steiner_first are positions in p, steiner_second in q.
/// @throws SolverError if rounding leaves a degenerate triangle.
PairTriangulation overlay_pair_triangulation(const std::vector<Vec2>& p,
                                             const std::vector<Vec2>& q);

}  // namespace morphkit
