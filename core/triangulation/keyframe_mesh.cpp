// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/keyframe_mesh.h"

#include <string>

#include "core/errors.h"

namespace morphkit {

CompatibleMesh KeyframeMesh::pair(int j, int k) const {
  const int count = static_cast<int>(shapes.size());
  for (const int i : {j, k}) {
    if (i < 0 || i >= count) {
      throw InvalidInput("KeyframeMesh::pair: shape " + std::to_string(i) + " is not in 0.." +
                         std::to_string(count - 1));
    }
  }
  CompatibleMesh mesh;
  mesh.source = shapes[static_cast<std::size_t>(j)];
  mesh.target = shapes[static_cast<std::size_t>(k)];
  mesh.triangles = triangles;
  mesh.boundary = boundary;
  mesh.holes = holes;
  mesh.num_input_vertices = num_input_vertices;
  return mesh;
}

KeyframeMesh KeyframeMesh::from_pair(const CompatibleMesh& mesh) {
  KeyframeMesh out;
  out.shapes = {mesh.source, mesh.target};
  out.triangles = mesh.triangles;
  out.boundary = mesh.boundary;
  out.holes = mesh.holes;
  out.num_input_vertices = mesh.num_input_vertices;
  return out;
}

}  // namespace morphkit
