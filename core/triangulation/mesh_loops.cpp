// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/mesh_loops.h"

namespace morphkit {

std::vector<std::vector<int>> mesh_loops(const CompatibleMesh& mesh) {
  std::vector<std::vector<int>> loops{mesh.boundary};
  loops.insert(loops.end(), mesh.holes.begin(), mesh.holes.end());
  return loops;
}

}  // namespace morphkit
