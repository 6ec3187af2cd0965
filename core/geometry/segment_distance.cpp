// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/segment_distance.h"

#include "core/geometry/closest_point_on_segment.h"

namespace morphkit {

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (p - closest_point_on_segment(p, a, b)).norm();
}

}  // namespace morphkit
