// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/edge_matrix.h"

namespace morphkit {

Eigen::Matrix2d edge_matrix(const Points2& V, int a, int b, int c) {
  Eigen::Matrix2d E;
  E.col(0) = (V.row(b) - V.row(a)).transpose();
  E.col(1) = (V.row(c) - V.row(a)).transpose();
  return E;
}

}  // namespace morphkit
