// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// Angle statistics of one triangle mesh (thesis Table 3.2). Angles in degrees.
struct AngleStats {
  double min_angle = 0.0;   ///< smallest interior angle over all triangles
  double mean_angle = 0.0;  ///< mean of all 3 #F angles (60 for any valid mesh; kept as a check)
  double pct_le_10 = 0.0;   ///< % of the 3 #F angles at or below 10 degrees
  double pct_le_15 = 0.0;   ///< % at or below 15 degrees
  double pct_le_20 = 0.0;   ///< % at or below 20 degrees
  /// Triangles positive only in exact arithmetic (degenerate_triangles()): they may flip in any
  /// program that computes in doubles.
  int degenerate_triangles = 0;
};

/// Quality metrics of a compatible mesh pair.
struct MeshQuality {
  int vertices = 0;
  int steiner_points = 0;  ///< #V minus num_input_vertices
  int triangles = 0;
  AngleStats source;
  AngleStats target;
  /// Mean over triangles of the edge deformation E of thesis eqs. 3.7-3.8:
  /// E_f = 1/3 sum_edges | |u_a u_b| - |v_a v_b| | / |u_a u_b|.
  double mean_edge_deformation = 0.0;
};

/// Computes MeshQuality of a mesh whose triangles are non-degenerate in both meshes.
/// A mesh without triangles gives zero statistics.
/// @throws InvalidInput if source and target differ in size, an index is out of range, or a
///   source edge has zero length (E divides by it).
MeshQuality mesh_quality(const CompatibleMesh& mesh);

/// AngleStats of one mesh (#V by 2 points, #F by 3 triangles). Each corner angle is
/// atan2(|cross|, dot) of its two edge vectors, accurate for slivers. The "at or below" thresholds
/// allow 1e-9 degrees of rounding. No triangles gives all zeros.
/// @throws InvalidInput if an index is out of range.
AngleStats angle_stats(const Points2& V, const Triangles& F);

}  // namespace morphkit
