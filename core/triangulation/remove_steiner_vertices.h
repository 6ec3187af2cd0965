// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Clean-up of a keyframe mesh: interior Steiner points that are not needed.
#include "core/triangulation/keyframe_mesh.h"

namespace morphkit {

/// Removes interior Steiner points where every shape allows it: for each Steiner vertex (index >=
/// num_input_vertices, not on a loop) in index order, its link polygon is re-triangulated by ear
/// clipping without it, an ear accepted only when it is clearly positive in every shape
/// (clearly_positive()), has no angle in any shape below the smallest angle of the triangles
/// around the vertex in that shape (so no shape's smallest angle gets worse), and its new edge is
/// not an edge of the mesh already; when no ear can be cut the vertex stays. Positive triangles in
/// a mesh whose loops stay as they were keep each shape an embedding, so a valid mesh stays valid
/// (the caller still checks). Vertices are renumbered without the removed ones (input vertices keep
/// their rows); loops are renumbered likewise.
/// @param[out] removed  the number of vertices removed, when not null.
KeyframeMesh remove_steiner_vertices(const KeyframeMesh& mesh, int* removed = nullptr);

}  // namespace morphkit
