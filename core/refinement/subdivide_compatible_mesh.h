// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// Midpoint subdivision of a compatible pair: every edge is split at its midpoint in both meshes
/// and every triangle becomes four (one at each corner and the middle one), each similar to it,
/// so every angle stays as it was (up to rounding) while the connectivity gains the freedom of
/// four times as many triangles. The input vertices keep their indices; the midpoints follow,
/// numbered in the order their edges first appear (triangle by triangle, edges ab, bc, ca); each
/// boundary midpoint goes into its loop (`boundary` or a hole of `holes`) between its edge's
/// two vertices. Per-triangle layers
/// are copied to the four triangles that replace it.
/// @param[in] mesh  a mesh that passes check_compatible_mesh()
/// @return the subdivided mesh: #V + #E vertices, 4 #F triangles
/// @throws InvalidInput if source and target differ in size or an index is out of range.
CompatibleMesh subdivide_compatible_mesh(const CompatibleMesh& mesh);

}  // namespace morphkit
