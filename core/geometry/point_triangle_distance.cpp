// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/point_triangle_distance.h"

#include <algorithm>

#include "core/geometry/segment_distance.h"

namespace morphkit {

double point_triangle_distance(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double s = orient2(a, b, c);
  const double u = orient2(a, b, p) * s, v = orient2(b, c, p) * s, w = orient2(c, a, p) * s;
  if (u >= 0 && v >= 0 && w >= 0) return 0;
  return std::min(
      {segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
}

}  // namespace morphkit
