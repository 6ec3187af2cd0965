// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/geometry/polygon_with_holes.h"
#include "core/triangulation/compatible_cuts.h"
#include "core/triangulation/compatible_triangulation.h"

namespace morphkit {

/// Compatible triangulation of two polygons with holes and corresponding vertices. The domain is
/// cut into simple polygons by compatible_cuts() (two cuts per hole, straight where a cut is
/// valid in both shapes, link paths with Steiner points otherwise), each pair of pieces is
/// triangulated by compatible_triangulation() (thesis Algorithm 3.1), and the pieces are merged
/// along the cuts (their vertices are shared). Without holes this is compatible_triangulation().
/// @param[in] P  source: valid (polygon_with_holes_problem()); loops of either orientation.
/// @param[in] Q  target: as many holes as P, each loop with as many vertices as P's loop of the
///   same index and the same orientation; row i of each loop corresponds to row i of P's.
/// @return a mesh that passes check_compatible_mesh(): vertices 0..N-1 are the outer loop's rows
///   then each hole's rows in order; Steiner points follow: points splitting loop edges (only when
///   small loops leave the cuts no free vertex: then every loop edge is halved, at most twice),
///   then points on cuts, then points inside pieces. `boundary` lists the outer loop's rows and
///   `holes[k]` hole k's rows, in input order, with any edge-splitting points between.
/// @throws InvalidInput if P or Q is not valid (message prefixed "source: " or "target: "), the
///   numbers of holes or of vertices of a loop differ ("source has 2 holes, target has 1"), or a
///   loop's orientations differ. @throws SolverError as compatible_cuts() and
///   compatible_triangulation() do.
CompatibleMesh compatible_triangulation_with_holes(
    const PolygonWithHoles& P, const PolygonWithHoles& Q,
    const CompatibleTriangulationOptions& options = {},
    CompatibleTriangulationStats* stats = nullptr, CompatibleCutStats* cut_stats = nullptr);

}  // namespace morphkit
