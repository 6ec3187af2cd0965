// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Compatible triangulation of a keyframe sequence: K >= 2 polygons, one mesh.
#include <vector>

#include "core/triangulation/compatible_triangulation.h"
#include "core/triangulation/keyframe_mesh.h"
#include "core/triangulation/keyframe_overlay.h"

namespace morphkit {

/// What keyframe_triangulation() did, for reports.
struct KeyframeTriangulationStats {
  /// of each pairwise triangulation (P_0, P_k), k = 1..K-1 (one entry for K = 2)
  std::vector<CompatibleTriangulationStats> pairs;
  KeyframeOverlayStats overlay;  ///< zero for K = 2
  int hub = 0;                   ///< the shape the pairwise meshes share (see below)
  int removed_steiner = 0;       ///< overlay vertices removed by remove_steiner_vertices()
};

/// One compatible triangulation of K >= 2 simple polygons with corresponding vertices. K = 2 is
/// compatible_triangulation() of the two, unchanged. For K > 2 each pair (P_h, P_k), k != h, is
/// triangulated by compatible_triangulation() and the K-1 meshes are overlaid in the plane of
/// the hub P_h (keyframe_overlay(): the common refinement, mapped into every P_k piecewise
/// linearly, each face triangulated identically in all K), then the result is checked
/// (check_keyframe_mesh()). The hub is shape 0, or when rounding leaves that overlay invalid the
/// next shape that gives a valid one (stats->hub). Then Steiner points that every shape can do
/// without are removed (remove_steiner_vertices()), the result checked again.
/// @param[in] shapes  K polygons, each #N by 2 and simple, all of one orientation; row i of each
///   corresponds to row i of the others.
/// @param[in] options  passed to every pairwise triangulation; options.progress sees the fraction
///   of pairs done (each pair's own progress scaled into its share).
/// @return a mesh that passes check_keyframe_mesh(); rows 0..N-1 are the input rows.
/// @throws InvalidInput for fewer than 2 shapes, different counts ("shape 2 has 7 vertices,
///   shape 0 has 8") or a polygon compatible_triangulation() refuses (prefixed "shape k: ").
///   @throws SolverError as compatible_triangulation() does, or if rounding left the overlay
///   invalid for every hub (the message names the problem with hub 0).
KeyframeMesh keyframe_triangulation(const std::vector<Points2>& shapes,
                                    const CompatibleTriangulationOptions& options = {},
                                    KeyframeTriangulationStats* stats = nullptr);

}  // namespace morphkit
