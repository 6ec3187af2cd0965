// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/polygon_centroid.h"

#include "core/errors.h"

namespace morphkit {

Vec2 polygon_centroid(const Points2& P) {
  double a2 = 0.0;
  Vec2 c(0.0, 0.0);
  for (Eigen::Index i = 0, j = P.rows() - 1; i < P.rows(); j = i++) {
    const double w = P(j, 0) * P(i, 1) - P(i, 0) * P(j, 1);
    a2 += w;
    c += w * Vec2(P(j, 0) + P(i, 0), P(j, 1) + P(i, 1));
  }
  if (a2 == 0.0) throw InvalidInput("polygon_centroid: the polygon has zero area");
  return c / (3.0 * a2);
}

}  // namespace morphkit
