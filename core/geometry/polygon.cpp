// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/polygon.h"

namespace morphkit {

double signed_area2(const Points2& P) {
  const Eigen::Index n = P.rows();
  double a = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index j = (i + 1) % n;
    a += P(i, 0) * P(j, 1) - P(j, 0) * P(i, 1);
  }
  return a;
}

}  // namespace morphkit
