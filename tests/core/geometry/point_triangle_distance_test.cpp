// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/point_triangle_distance.h"

#include <algorithm>
#include <catch2/catch.hpp>

#include "core/geometry/segment_distance.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("point triangle distance: inside, on the boundary, beside an edge and a corner",
          "[geometry]") {
  const Vec2 a(0, 0), b(4, 0), c(0, 3);
  CHECK(point_triangle_distance(Vec2(1, 1), a, b, c) == 0);
  CHECK(point_triangle_distance(Vec2(2, 0), a, b, c) == 0);
  CHECK(point_triangle_distance(a, a, b, c) == 0);
  CHECK(point_triangle_distance(Vec2(2, -2), a, b, c) == 2);
  CHECK(point_triangle_distance(Vec2(-3, -4), a, b, c) == 5);
  // Beyond the hypotenuse 3x + 4y = 12: distance (3x + 4y - 12) / 5.
  CHECK(point_triangle_distance(Vec2(4, 3), a, b, c) == Approx(12.0 / 5).epsilon(1e-15));
  // Either orientation.
  CHECK(point_triangle_distance(Vec2(1, 1), a, c, b) == 0);
  CHECK(point_triangle_distance(Vec2(2, -2), a, c, b) == 2);
}

TEST_CASE("point triangle distance: 0 exactly inside, else the nearest edge", "[geometry]") {
  Random r(32);
  for (int i = 0; i < 300; ++i) {
    const Vec2 a(r.uniform(-3, 3), r.uniform(-3, 3)), b(r.uniform(-3, 3), r.uniform(-3, 3)),
        c(r.uniform(-3, 3), r.uniform(-3, 3));
    if (std::abs(orient2(a, b, c)) < 1e-3) continue;
    const Vec2 p(r.uniform(-5, 5), r.uniform(-5, 5));
    const double d = point_triangle_distance(p, a, b, c);
    const double s = orient2(a, b, c);
    const bool inside =
        orient2(a, b, p) * s >= 0 && orient2(b, c, p) * s >= 0 && orient2(c, a, p) * s >= 0;
    if (inside) {
      CHECK(d == 0);
    } else {
      CHECK(d > 0);
      CHECK(d == std::min({segment_distance(p, a, b), segment_distance(p, b, c),
                           segment_distance(p, c, a)}));
    }
    // Barycentric combinations are inside.
    const double u = r.uniform(), v = r.uniform() * (1 - u);
    CHECK(point_triangle_distance(a + u * (b - a) + v * (c - a), a, b, c) < 1e-12);
  }
}
