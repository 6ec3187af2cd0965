// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A pair of triangle meshes with one shared connectivity (a compatible triangulation).
#include <vector>

#include "core/geometry/polygon.h"
#include "core/geometry/triangle_layers.h"

namespace morphkit {

/// Two triangulations of two polygons that share every vertex index and every triangle.
/// Invariants (checked by check_compatible_mesh()):
/// - source and target have the same number of rows #V;
/// - rows 0..num_input_vertices-1 are the input polygon vertices in input order, Steiner points
/// follow;
/// - every triangle is counter-clockwise with strictly positive area in both meshes;
/// - the triangles form a disk whose boundary loop is `boundary`;
/// - the boundary is a simple polygon in each mesh, except that a source with a per-triangle depth
///   (layers.depth, a posed body from pose-deform) may overlap itself: it is drawn far to near.
struct CompatibleMesh {
  Points2 source;       ///< #V by 2 source vertex positions
  Points2 target;       ///< #V by 2 target vertex positions
  Triangles triangles;  ///< #F by 3, counter-clockwise in both meshes
  std::vector<int>
      boundary;  ///< boundary loop, in input order (0..N-1, boundary Steiner points between)
  int num_input_vertices = 0;  ///< N: vertices that came from the input polygons
  TriangleLayers layers;       ///< optional per-triangle depth and body parts of the source
};

}  // namespace morphkit
