// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// K triangle meshes with one shared connectivity: a compatible triangulation of a keyframe
/// sequence of K >= 2 shapes.
#include <vector>

#include "core/geometry/polygon.h"
#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// K triangulations of K polygons that share every vertex index and every triangle. The
/// invariants are those of CompatibleMesh for every pair of shapes (checked by
/// check_keyframe_mesh()): every shape has #V rows, rows 0..num_input_vertices-1 are the input
/// vertices in input order, every triangle is counter-clockwise with strictly positive area in
/// every shape, the triangles form a disk (or a disk with holes) bounded by `boundary` (and
/// `holes`), and the boundary is a simple polygon in every shape. With K = 2, shapes[0] and
/// shapes[1] are a CompatibleMesh's source and target.
struct KeyframeMesh {
  std::vector<Points2> shapes;  ///< K entries, each #V by 2 vertex positions
  Triangles triangles;          ///< #F by 3, counter-clockwise in every shape
  std::vector<int> boundary;    ///< outer loop, in input order (boundary Steiner points between)
  std::vector<std::vector<int>> holes;  ///< one loop per hole, as in CompatibleMesh
  int num_input_vertices = 0;           ///< N: vertices that came from the input polygons

  /// The compatible mesh of shapes j (source) and k (target): same triangles, loops and N, no
  /// layers. @throws InvalidInput if j or k is not in 0..K-1.
  CompatibleMesh pair(int j, int k) const;

  /// The two-shape keyframe mesh of a compatible mesh (its layers are dropped).
  static KeyframeMesh from_pair(const CompatibleMesh& mesh);
};

}  // namespace morphkit
