// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/triangle_intersection_area.h"

#include <vector>

namespace morphkit {

double triangle_intersection_area(const std::array<Vec2, 3>& a, const std::array<Vec2, 3>& b) {
  std::vector<Vec2> poly(a.begin(), a.end()), next;
  for (int e = 0; e < 3 && !poly.empty(); ++e) {
    const Vec2 p = b[e], q = b[(e + 1) % 3];
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2& s = poly[i];
      const Vec2& t = poly[(i + 1) % poly.size()];
      const double ds = orient2(p, q, s), dt = orient2(p, q, t);
      if (ds >= 0) next.push_back(s);
      if ((ds >= 0) != (dt >= 0)) next.push_back(s + (ds / (ds - dt)) * (t - s));
    }
    poly.swap(next);
  }
  double area2 = 0;
  for (std::size_t i = 0; i < poly.size(); ++i)
    area2 += cross2(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * area2;
}

}  // namespace morphkit
