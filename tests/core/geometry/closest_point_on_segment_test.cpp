// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/closest_point_on_segment.h"

#include <catch2/catch.hpp>

#include "core/posture/random.h"

using namespace morphkit;

TEST_CASE("closest point on segment: interior, both ends, and a point segment", "[geometry]") {
  const Vec2 a(0, 0), b(4, 0);
  CHECK(closest_point_on_segment(Vec2(1, 3), a, b) == Vec2(1, 0));
  CHECK(closest_point_on_segment(Vec2(-2, 1), a, b) == a);
  CHECK(closest_point_on_segment(Vec2(7, -1), a, b) == b);
  CHECK(closest_point_on_segment(Vec2(2, 0), a, b) == Vec2(2, 0));
  // a == b: the point itself, no division by zero (traps are on in Debug test runs).
  CHECK(closest_point_on_segment(Vec2(5, 5), Vec2(1, 2), Vec2(1, 2)) == Vec2(1, 2));
}

TEST_CASE("closest point on segment: on the segment and nearer than any other sample",
          "[geometry]") {
  Random r(21);
  for (int i = 0; i < 200; ++i) {
    const Vec2 a(r.uniform(-3, 3), r.uniform(-3, 3)), b(r.uniform(-3, 3), r.uniform(-3, 3));
    const Vec2 p(r.uniform(-6, 6), r.uniform(-6, 6));
    const Vec2 q = closest_point_on_segment(p, a, b);
    // q lies on ab: collinear and between the ends.
    CHECK(std::abs(cross2(b - a, q - a)) < 1e-9);
    CHECK((q - a).dot(b - a) >= -1e-12);
    CHECK((q - b).dot(a - b) >= -1e-12);
    const double d = (p - q).norm();
    for (int k = 0; k <= 20; ++k) {
      const Vec2 s = a + (k / 20.0) * (b - a);
      CHECK(d <= (p - s).norm() + 1e-12);
    }
  }
}
