// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <optional>
#include <vector>

#include "core/triangulation/compatible_mesh.h"
#include "core/triangulation/mesh_quality.h"
#include "core/triangulation/modulus_angle_bound.h"

namespace morphkit {

/// Summary of a list of values: mean, extremes, percentiles (nearest rank) and a histogram.
struct Distribution {
  double mean = 0.0, min = 0.0, max = 0.0;
  double p50 = 0.0, p90 = 0.0, p99 = 0.0;
  double bin_width = 0.0;   ///< histogram bin i counts values in [i w, (i + 1) w)
  std::vector<int> counts;  ///< histogram; the last bin also counts every larger value
};

/// Per-mesh figures of a MeshEvaluation.
struct MeshSideEvaluation {
  AngleStats angles;          ///< min/mean angle, % of angles <= 10, 15, 20 degrees (Table 3.2),
                              ///< degenerate triangles
  double corner_limit = 0.0;  ///< smallest interior corner angle over every boundary loop (the
                              ///< outer loop and each hole), degrees: no triangulation keeping
                              ///< the loops has a larger minimum angle
  /// Size grading: over the interior edges, the 95th percentile (nearest rank) of the larger
  /// over the smaller area of the two triangles on the edge (1 for a uniform mesh; 0 without
  /// interior edges).
  double adjacent_area_ratio_p95 = 0.0;
};

/// Quality metrics of a compatible mesh pair (thesis 3.6.2): what ct-eval reports.
struct MeshEvaluation {
  /// boundary_steiner_points: Steiner points on any loop (the outer loop or a hole).
  int vertices = 0, steiner_points = 0, boundary_steiner_points = 0, triangles = 0;
  MeshSideEvaluation source, target;
  std::vector<double> edge_deformation;  ///< E per triangle, thesis eqs. 3.7-3.8
  Distribution edge_deformation_stats;   ///< of edge_deformation, bins over [0, histogram_max]
  /// Per triangle, (target area / source area) divided by (total target / total source area):
  /// 1 everywhere for a uniformly scaled pair. Histogram over [0, 4].
  Distribution area_ratio;
  /// Per triangle corner, |target angle - source angle| in degrees. Histogram over [0, 180].
  Distribution angle_change;
  /// The bound on any compatible mesh of these boundaries (modulus_angle_bound()); not computed
  /// by evaluate_mesh() (it costs C(N, 4) solves): the caller sets it (ct-eval --modulus-bound).
  std::optional<ModulusAngleBound> modulus_bound;
};

/// Options of evaluate_mesh().
struct MeshEvaluationOptions {
  int histogram_bins = 20;     ///< bins of each histogram (>= 1). Default 20.
  double histogram_max = 1.0;  ///< E histogram range [0, max] (> 0). Default 1.
};

/// Evaluates a valid compatible mesh (check_compatible_mesh()).
/// @throws InvalidInput if the counts differ, an index is out of range, a source edge has zero
///   length, or the options are out of range.
MeshEvaluation evaluate_mesh(const CompatibleMesh& mesh, const MeshEvaluationOptions& options = {});

}  // namespace morphkit
