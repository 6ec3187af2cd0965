// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include "core/geometry/polygon.h"

namespace morphkit {

/// The 2 by 2 edge matrix [V_b - V_a, V_c - V_a] of triangle (a, b, c) of V (#V by 2): its
/// determinant is twice the signed area (positive when counter-clockwise), and the affine map
/// from triangle T of P to triangle T of Q has the linear part edge_matrix(Q) edge_matrix(P)^-1.
Eigen::Matrix2d edge_matrix(const Points2& V, int a, int b, int c);

}  // namespace morphkit
