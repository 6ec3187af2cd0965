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

/// The `is_valid` check of a compatible triangulation. Verifies, in this order:
/// equal vertex counts; 3 <= num_input_vertices <= #V; finite coordinates; at least one triangle;
/// indices in range and distinct per triangle; every vertex used; every triangle with strictly
/// positive signed area (double precision) in source and target; every edge shared by at most two
/// triangles, with opposite orientations (manifold, consistently oriented); the edges used once
/// forming one loop per entry of `mesh.holes` plus one; Euler characteristic V - E + F = 1 - #holes
/// (a disk, or a disk with holes), or with C > 1 connected components (parts, mesh_components())
/// parts minus holes, 2C - (1 + #holes); `mesh.boundary` and each hole equal to one of those loops
/// up to a cyclic start, in either direction; input vertices in increasing cyclic order along
/// `mesh.boundary` (0..N0-1) and then along each hole in turn (the next range), so every input
/// loop is kept, in order (for clockwise input, `mesh.boundary` is the reverse of the triangles'
/// counter-clockwise loop); and the boundary a simple polygon in each mesh (validate_polygon()),
/// with holes also every hole simple, inside the boundary, no two loops touching
/// (polygon_with_holes_problem()), which with positive triangles makes each mesh an embedding;
/// with several parts, `mesh.boundary` part 0's outer loop and the parts valid and disjoint
/// (parts_problem()). The
/// one exception: a source with a per-triangle depth (mesh.layers) may overlap itself, so its loop
/// need not be simple. The layers, when present, must have one entry per triangle
/// (check_triangle_layers()). Never throws on a malformed mesh: it reports the first problem, one
/// line, naming the triangle, edge or vertex and the mesh ("source"/"target") concerned.
MeshValidity check_compatible_mesh(const CompatibleMesh& mesh);

}  // namespace morphkit
