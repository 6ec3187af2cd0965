// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/clearly_positive.h"

#include <algorithm>

namespace morphkit {

bool clearly_positive(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double scale =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return orient2(a, b, c) > 1e-12 * scale;
}

}  // namespace morphkit
