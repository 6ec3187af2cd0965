// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/check_keyframe_mesh.h"

#include <string>

namespace morphkit {

MeshValidity check_keyframe_mesh(const KeyframeMesh& mesh) {
  const int count = static_cast<int>(mesh.shapes.size());
  if (count < 2) {
    return {false,
            "a keyframe mesh needs at least 2 shapes, this one has " + std::to_string(count)};
  }
  for (int k = 1; k < count; ++k) {
    MeshValidity v = check_compatible_mesh(mesh.pair(0, k));
    if (!v.ok) {
      if (count > 2) v.problem = "shapes 0 and " + std::to_string(k) + ": " + v.problem;
      return v;
    }
  }
  return {};
}

}  // namespace morphkit
