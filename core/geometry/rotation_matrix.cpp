// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/rotation_matrix.h"

#include <cmath>

namespace morphkit {

Eigen::Matrix2d rotation_matrix(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

}  // namespace morphkit
