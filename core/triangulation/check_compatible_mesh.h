// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// Result of check_compatible_mesh(): ok, or the first problem found, as one line.
struct MeshValidity {
  bool ok = true;
  std::string problem;  ///< empty when ok
};

/// The `is_valid` check of a compatible triangulation. Verifies, in both meshes:
/// equal vertex counts; finite coordinates; indices in range; every triangle with strictly positive
/// signed area; every edge shared by at most two triangles, with opposite orientations (manifold,
/// consistently oriented); one boundary loop equal (up to a cyclic start) to `mesh.boundary`;
/// Euler characteristic 1 (a disk); every vertex used; boundary vertices 0..N-1 in increasing
/// cyclic order; and the boundary loop traced as a simple polygon in each mesh.
/// Never throws on a malformed mesh: it reports the problem.
MeshValidity check_compatible_mesh(const CompatibleMesh& mesh);

}  // namespace morphkit
