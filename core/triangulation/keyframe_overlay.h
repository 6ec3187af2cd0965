// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The common refinement of several compatible triangulations that share their first polygon.
#include <vector>

#include "core/triangulation/compatible_mesh.h"
#include "core/triangulation/keyframe_mesh.h"

namespace morphkit {

/// What keyframe_overlay() added, for reports.
struct KeyframeOverlayStats {
  int pair_steiner = 0;   ///< Steiner points of the pairwise meshes, summed (shared ones once)
  int crossings = 0;      ///< points where edges of two pairwise meshes cross
  int centre_points = 0;  ///< face centroids added to fan faces that no corner could fan
  int faces = 0;          ///< faces of the overlay
};

/// Overlays compatible meshes of (P_0, P_k), k = 1..K-1, in P_0's plane and makes one mesh of
/// the K shapes. Each pairwise mesh is a triangulation T_k of P_0 (its source) mapped piecewise
/// linearly onto P_k (its target). All edges of all T_k are overlaid (segment_overlay(): shared
/// edges merged, touching points and crossings split exactly or at their computed point), so each
/// face of the overlay lies inside one triangle of every T_k and is convex. Every overlay vertex
/// is mapped to each P_k through the T_k triangle that contains it (its own position when it is a
/// vertex of T_k), so every face is a convex polygon in every shape. A face with more than 3
/// vertices is fanned from the first corner whose fan is strictly positive (exact orientation) in
/// all K shapes, else from its vertex centroid (a new vertex: the mean of the face's vertices in
/// each shape, strictly inside a convex face).
/// @param[in] pairs  K-1 >= 1 valid meshes with the same num_input_vertices N, the same boundary
///   and the same source rows 0..N-1 (P_0), no holes.
/// @return shapes[0] = the overlay in P_0's plane, shapes[k] its image in P_k; rows 0..N-1 are
///   the input vertices, then the pairwise Steiner points (mesh 1's, mesh 2's, ...; equal points
///   once), the crossings, the centroids. It is not checked here: keyframe_triangulation() does.
/// @throws InvalidInput if the meshes do not share P_0 or have holes.
KeyframeMesh keyframe_overlay(const std::vector<CompatibleMesh>& pairs,
                              KeyframeOverlayStats* stats = nullptr);

}  // namespace morphkit
