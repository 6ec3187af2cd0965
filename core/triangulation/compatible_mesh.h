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
/// - the triangles form a disk whose boundary loop is `boundary`, or with holes a disk with
///   holes.size() holes: one boundary loop per entry of `holes` besides `boundary`; or several
///   parts (connected components, see mesh_components()), each a disk with holes, the first
///   bounded by `boundary`, and `holes` then holds every further loop part by part (part 0's
///   holes, part 1's outer loop and its holes, ...), so code that treats every loop as a
///   boundary needs no change;
/// - the input vertices are numbered along the loops: `boundary` holds 0..N0-1 in order, hole 0
///   the next N1 indices in order, and so on (Steiner points may sit between them);
/// - the boundary is a simple polygon in each mesh, each hole inside it, no two loops touching,
///   except that a source with a per-triangle depth
///   (layers.depth, a posed body from pose-deform) may overlap itself: it is drawn far to near.
struct CompatibleMesh {
  Points2 source;             ///< #V by 2 source vertex positions
  Points2 target;             ///< #V by 2 target vertex positions
  Triangles triangles;        ///< #F by 3, counter-clockwise in both meshes
  std::vector<int> boundary;  ///< outer loop, in input order (boundary Steiner points between)
  /// one loop per hole (with several parts: every loop after `boundary`), in input order, in the
  /// same indexing as `boundary`; empty for a disk
  std::vector<std::vector<int>> holes;
  int num_input_vertices = 0;  ///< N: vertices that came from the input polygons
  TriangleLayers layers;       ///< optional per-triangle depth and body parts of the source
};

}  // namespace morphkit
