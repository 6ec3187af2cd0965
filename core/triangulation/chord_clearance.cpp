// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/chord_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace morphkit {

double chord_clearance(const std::vector<Vec2>& poly, const Vec2& p, const Vec2& q, int skip_a,
                       int skip_b) {
  const Vec2 d = q - p;
  const double len2 = d.squaredNorm();
  double m = std::numeric_limits<double>::infinity();
  for (int k = 0; k < static_cast<int>(poly.size()); ++k) {
    if (k == skip_a || k == skip_b) continue;
    const double t = std::clamp((poly[k] - p).dot(d) / len2, 0.0, 1.0);
    m = std::min(m, (poly[k] - p - t * d).squaredNorm());
  }
  return std::sqrt(m / len2);
}

}  // namespace morphkit
