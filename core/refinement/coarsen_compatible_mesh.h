// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>

#include "core/refinement/refinement_mesh.h"

namespace morphkit {

/// What coarsen_compatible_mesh() did.
struct CoarseningResult {
  int collapses = 0;  ///< Steiner vertices removed
  int flips = 0;      ///< edge flips applied around them
  int moves = 0;      ///< smoothing moves applied around them
};

/// Removes Steiner vertices of a refined pair while every triangle keeps its angles at least
/// floor[side] (degrees) in mesh `side` (side 0 source, 1 target): sweeps over the Steiner
/// vertices, newest first, contracting each onto the neighbour with the shortest edge (the
/// product of its lengths in both meshes) that RefinementMesh::try_collapse_keeping() accepts,
/// then flipping and smoothing around it (which never lowers an angle minimum) and, where a
/// triangle is still below a floor, polishing the vertices within three rings of it
/// (RefinementSmoother::polish_interior() on that region), until a sweep
/// removes nothing; after the first sweep only vertices within four rings of a removal are
/// tried again. Where floor[0] == floor[1] and no max_edge is set, a contraction that keeps the
/// floors by itself is made in place; any other is tried on a copy of the mesh. Refinement
/// splits where the worst triangle is, and later moves make many of those points unnecessary;
/// this takes them out again. The mesh stays valid, no mesh drops
/// below min(its minimum before, its floor), input vertices keep their indices, deterministic.
/// With max_edge > 0 no removal leaves an edge longer than that in either mesh.
CoarseningResult coarsen_compatible_mesh(RefinementMesh& mesh, const std::array<double, 2>& floor,
                                         double max_edge = 0.0);

}  // namespace morphkit
