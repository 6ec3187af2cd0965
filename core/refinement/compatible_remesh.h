// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>

#include "core/refinement/refinement_mesh.h"

namespace morphkit {

/// Options of remesh_compatible().
struct CompatibleRemeshOptions {
  /// Target edge length per mesh (source, target), mesh units; 0 = the mean length of that
  /// mesh's input boundary edges.
  std::array<double, 2> edge_length{0.0, 0.0};
  /// The target grows with the distance d from the boundary: L + grading * d (0 = uniform).
  double grading = 0.5;
  int rounds = 8;              ///< split / collapse / flip / relax rounds
  int relax_sweeps = 4;        ///< relaxation sweeps per round
  bool keep_boundary = false;  ///< never split boundary edges
  int max_vertices = 1 << 30;  ///< no split once the mesh has this many vertices
};

/// What remesh_compatible() did.
struct CompatibleRemeshResult {
  std::array<double, 2> edge_length{};  ///< the target lengths at the boundary
  int splits = 0;                       ///< edge midpoints inserted
  int boundary_splits = 0;              ///< of which on boundary edges
  int collapses = 0;                    ///< Steiner edges contracted
  int flips = 0;                        ///< valence flips
  int moves = 0;                        ///< relaxation moves (a vertex in one mesh)
};

/// Isotropic remeshing of a compatible pair (Botsch-Kobbelt 2004, with one connectivity for both
/// meshes). Edge lengths are measured relative to the targets in the metric both meshes share,
/// the geometric mean sqrt(l_source / L_source * l_target / L_target), where each target is
/// L + grading * (distance of the edge's midpoint from that mesh's nearest loop, outer or hole):
/// fine along the boundary, coarser inside. Each round splits every edge longer than 4/3 there (the
/// midpoint in both meshes), contracts interior Steiner edges shorter than 4/5 (when no edge at the
/// kept vertex grows past 4/3 of its mesh's target), flips edges toward the ideal valences (6
/// inside; at a boundary vertex its corner, averaged over both meshes, over 60 degrees) where the
/// quadrilateral is convex in both meshes, and relaxes every free vertex of each mesh on its own
/// toward well-shaped triangles (a lower squared mean-ratio measure (l0^2 + l1^2 + l2^2) / (2
/// sqrt(3) area) of its triangles). The two meshes share only their connectivity, so this gives one
/// that both can carry with better-shaped triangles; the angle-guarded local operations of
/// refine_compatible_mesh() then polish it. Where the boundary correspondence forces a region to be
/// long and thin in one mesh and round in the other, no connectivity makes both well shaped (the
/// map between them is far from conformal). Every operation keeps both meshes valid
/// (RefinementMesh); angles may drop on the way.
CompatibleRemeshResult remesh_compatible(RefinementMesh& mesh,
                                         const CompatibleRemeshOptions& options = {});

}  // namespace morphkit
