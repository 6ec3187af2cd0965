// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/triangle_gradients.h"

#include <Eigen/Dense>
#include <cmath>

#include "core/errors.h"

namespace morphkit {

Eigen::Matrix<double, 2, 3> triangle_gradients(const Vec2& a, const Vec2& b, const Vec2& c) {
  Eigen::Matrix2d E;
  E.col(0) = b - a;
  E.col(1) = c - a;
  const double det = E.determinant();
  if (!(std::isfinite(det) && det != 0)) {
    throw InvalidInput("triangle_gradients: degenerate triangle");
  }
  const Eigen::Matrix2d inv = E.inverse();
  Eigen::Matrix<double, 2, 3> G;
  G.col(1) = inv.row(0).transpose();
  G.col(2) = inv.row(1).transpose();
  G.col(0) = -G.col(1) - G.col(2);
  return G;
}

}  // namespace morphkit
