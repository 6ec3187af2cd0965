// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// Every boundary loop of a compatible mesh: `boundary` first, then each of `holes` in order
/// (one loop for a disk). For code that treats hole loops as boundaries like the outer loop.
std::vector<std::vector<int>> mesh_loops(const CompatibleMesh& mesh);

}  // namespace morphkit
