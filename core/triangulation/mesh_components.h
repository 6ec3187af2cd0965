// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// One part of a compatible mesh: its loops as indices into mesh_loops(mesh).
struct MeshComponent {
  int outer = 0;           ///< the part's outer loop
  std::vector<int> holes;  ///< the part's holes, in loop order
};

/// The parts of a compatible mesh (connected components of its triangles, vertex_components()),
/// in the order of their first loop in mesh_loops(mesh). A part's outer loop is its loop of
/// largest absolute area in the target (in a valid mesh it encloses the others); the other loops
/// are its holes. One entry for a disk or a disk with holes.
/// @throws InvalidInput for a triangle or loop index out of range or an empty loop.
std::vector<MeshComponent> mesh_components(const CompatibleMesh& mesh);

}  // namespace morphkit
