// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The least-squares solve of rigid interpolation (thesis eq. 4.10) for prescribed per-triangle
/// maps, with the untangling rounds of ArapOptions: shared by ArapInterpolator and
/// KeyframeInterpolator.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/geometry/polygon.h"

namespace morphkit {

/// The untangling options of ArapOptions (see there): rounds, factor, ratio.
struct UntangleOptions {
  int rounds = 12;
  double factor = 8.0;
  double ratio = 0.1;
};

/// Factorises once the normal matrix of sum_f w_f || B_f - M_f ||_F^2 over the placements V of a
/// rest mesh, B_f the Jacobian of the affine map from rest triangle f to triangle f of V, with
/// one vertex fixed per connected component (part) of the mesh, unit weights. solve() takes the
/// prescribed maps M_f and the fixed vertices' positions and returns V.
class ArapFrameSolver {
public:
  /// @param rest   #V by 2, every triangle of F non-degenerate (the caller checks orientation).
  /// @param F      #F by 3 indices in range.
  /// @param fixed  a vertex whose position solve() prescribes, in [0, #V); in every other part
  ///   (vertex_components()) its first vertex is fixed too (fixed_vertices()).
  /// @throws SolverError if the factorisation fails.
  ArapFrameSolver(const Points2& rest, const Triangles& F, int fixed,
                  const UntangleOptions& untangle);
  ~ArapFrameSolver();
  ArapFrameSolver(ArapFrameSolver&&) noexcept;
  ArapFrameSolver& operator=(ArapFrameSolver&&) noexcept;

  /// The minimiser with fixed_vertices()[k] at row k of fixed_at (one row per part), into `out`
  /// (#V by 2). When it has folded
  /// triangles, the triangles with det B_f <= ratio * map_dets[f] have their weight multiplied by
  /// `factor` and the frame is solved again (a new factorisation), up to `rounds` times; the
  /// frame with the fewest folded triangles is kept.
  /// @param maps      #F prescribed maps M_f.
  /// @param map_dets  #F their determinants (positive), as the caller computes them.
  /// @throws InvalidInput if fixed_at does not have one row per part.
  void solve(const std::vector<Eigen::Matrix2d>& maps, const Eigen::VectorXd& map_dets,
             const Eigen::Matrix<double, Eigen::Dynamic, 2>& fixed_at, Points2& out) const;

  /// Per part k (vertex_components() numbering) the vertex solve() fixes: `fixed` in its part.
  const std::vector<int>& fixed_vertices() const;
  /// #V part of each vertex (vertex_components()).
  const std::vector<int>& components() const;

  /// #V area weights w_i (sum 1): the source area of the triangles at vertex i over 3 times the
  /// rest area, so that sum_i w_i v_i is the area-weighted centroid.
  const Eigen::VectorXd& centroid_weights() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morphkit
