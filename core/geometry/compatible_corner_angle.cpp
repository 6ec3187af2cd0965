// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/compatible_corner_angle.h"

#include <algorithm>
#include <cmath>

namespace morphkit {

double compatible_corner_angle(double a, double b) {
  // Every corner is below 180 degrees: k > max(a, b) / 180.
  const int k_min = static_cast<int>(std::floor(std::max(a, b) / 180.0)) + 1;
  double best = 0.0;
  for (int k = k_min; k <= k_min + 64; ++k) {
    const double x = a / k, y = b / k;
    best = std::max(best, std::min({x, y, (180.0 - x) / 2.0, (180.0 - y) / 2.0}));
  }
  return best;
}

}  // namespace morphkit
