// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <vector>

#include "core/geometry/vec2.h"

namespace morphkit {

/// A compatible triangulation of one final sub-polygon pair, over local indices: 0..n-1 are the
/// polygon vertices, n.. the interior Steiner points listed in `steiner_first` / `steiner_second`.
struct PairTriangulation {
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise in both polygons
  std::vector<Vec2> steiner_first;            ///< Steiner positions in the first polygon argument
  std::vector<Vec2> steiner_second;           ///< the same points in the second polygon argument
};

/// Compatible triangulation of a sub-polygon pair whose `convex` member has no reflex vertex
/// (thesis 3.1, 3.3.2): constrained Delaunay triangulation of `free`, mapped onto `convex`.
/// An interior edge joining two vertices of one straight side of `convex` (collinear link-path
/// points) would map to a zero-area triangle, so it is split at its midpoint, whose image follows
/// from mean value coordinates (eqs. 3.3-3.6); an edge inside a straight run of `free` is flipped
/// away (or split). The result is valid in both polygons (Floater 2003).
/// @param[in] free    #n counter-clockwise simple polygon
/// @param[in] convex  #n counter-clockwise weakly convex polygon, vertex i corresponds to free[i]
/// @throws SolverError if a triangle still degenerates (numerically) in either polygon.
PairTriangulation triangulate_convex_pair(const std::vector<Vec2>& free,
                                          const std::vector<Vec2>& convex);

}  // namespace morphkit
