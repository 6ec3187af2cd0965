// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/triangulation/compatible_triangulation_with_holes.h"

namespace morphkit {

/// Compatible triangulation of two shapes of several parts, part k of P corresponding to part k
/// of Q (match_parts() pairs them): each pair is triangulated by
/// compatible_triangulation_with_holes() and the meshes are merged into one, whose connected
/// components are the parts (mesh_components()). With one part this is
/// compatible_triangulation_with_holes() exactly.
/// @param[in] P  source parts, valid together (parts_problem()).
/// @param[in] Q  target parts: as many as P, part k with as many holes as P's part k and loops
///   of the same vertex counts and orientations; row i of each loop corresponds to row i of P's.
/// @return a mesh that passes check_compatible_mesh(): vertices 0..N-1 are the input loops'
///   rows part by part (part 0's outer loop, its holes, part 1's outer loop, ...); then each
///   part's Steiner points, part by part. `boundary` is part 0's outer loop; `holes` every other
///   loop in that order.
/// @throws InvalidInput if P or Q is not valid ("source: part 1: ..."), the numbers of parts
///   differ ("source has 2 parts, target has 3"), or as compatible_triangulation_with_holes()
///   for a part pair (the message prefixed "part k: "). @throws SolverError as it does.
CompatibleMesh compatible_triangulation_of_parts(const std::vector<PolygonWithHoles>& P,
                                                 const std::vector<PolygonWithHoles>& Q,
                                                 const CompatibleTriangulationOptions& options = {},
                                                 CompatibleTriangulationStats* stats = nullptr,
                                                 CompatibleCutStats* cut_stats = nullptr);

}  // namespace morphkit
