// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The per-triangle affine maps between two placements of one mesh, split by polar decomposition
/// (thesis 4.1.3): what rigid interpolation interpolates.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/polygon.h"

namespace morphkit {

/// Per triangle f, the linear part A_f of the affine map from triangle f of `from` to triangle f
/// of `to`, split as A_f = R(angle_f) S_f.
struct TriangleMaps {
  Eigen::VectorXd angles;                  ///< #F naive angles in (-pi, pi] (radians, CCW)
  std::vector<Eigen::Matrix2d> stretches;  ///< #F symmetric S_f, positive definite if det A_f > 0
  Eigen::VectorXd min_angles;  ///< #F smallest corner angle in degrees, over `from` and `to`
};

/// The 2D polar decomposition of every triangle's map: the closest rotation to A turns by
/// atan2(A_10 - A_01, A_00 + A_11), and S = R^T A (symmetrised against rounding).
/// @param from, to  #V by 2 placements; every triangle non-degenerate in `from` (the caller
///   checks orientation: with det A_f <= 0 S_f is not positive definite).
/// @param F         #F by 3 vertex indices in range.
TriangleMaps triangle_maps(const Points2& from, const Points2& to, const Triangles& F);

}  // namespace morphkit
