// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/closed_segments_intersect.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/orient2d_sign.h"

namespace morphkit {
namespace {

// p is collinear with segment ab: is it inside the closed segment?
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

}  // namespace

bool closed_segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d,
                               Vec2* at) {
  const int d1 = orient2d_sign(c, d, a);
  const int d2 = orient2d_sign(c, d, b);
  const int d3 = orient2d_sign(a, b, c);
  const int d4 = orient2d_sign(a, b, d);
  if (d1 * d2 < 0 && d3 * d4 < 0) {
    if (at) {
      const double ta = std::abs(orient2(c, d, a));
      const double tb = std::abs(orient2(c, d, b));
      const double t = ta + tb > 0.0 ? ta / (ta + tb) : 0.5;
      *at = a + t * (b - a);
    }
    return true;
  }
  const Vec2* touching = nullptr;
  if (d1 == 0 && on_segment(c, d, a)) {
    touching = &a;
  } else if (d2 == 0 && on_segment(c, d, b)) {
    touching = &b;
  } else if (d3 == 0 && on_segment(a, b, c)) {
    touching = &c;
  } else if (d4 == 0 && on_segment(a, b, d)) {
    touching = &d;
  }
  if (touching != nullptr && at != nullptr) *at = *touching;
  return touching != nullptr;
}

}  // namespace morphkit
