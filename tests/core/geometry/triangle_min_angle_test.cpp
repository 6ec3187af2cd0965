// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/triangle_min_angle.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/geometry/pi.h"
#include "core/geometry/triangle_angles.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("triangle min angle: known values", "[geometry]") {
  CHECK(triangle_min_angle(Vec2(0, 0), Vec2(4, 0), Vec2(0, 3)) ==
        Approx(std::atan2(3.0, 4.0)).epsilon(1e-15));
  CHECK(triangle_min_angle(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, std::sqrt(0.75))) ==
        Approx(kPi / 3).epsilon(1e-15));
  CHECK(triangle_min_angle(Vec2(0, 0), Vec2(10, 0), Vec2(0, 1)) ==
        Approx(std::atan(0.1)).epsilon(1e-15));
  CHECK(triangle_min_angle(Vec2(0, 0), Vec2(1, 0), Vec2(3, 0)) == 0);
}

TEST_CASE("triangle min angle: the minimum of triangle_angles, at most pi / 3", "[geometry]") {
  Random r(12);
  for (int i = 0; i < 300; ++i) {
    const Vec2 a(r.uniform(-1, 1), r.uniform(-1, 1)), b(r.uniform(-1, 1), r.uniform(-1, 1)),
        c(r.uniform(-1, 1), r.uniform(-1, 1));
    const auto t = triangle_angles(a, b, c);
    const double m = triangle_min_angle(a, b, c);
    CHECK(m == std::min({t[0], t[1], t[2]}));
    CHECK(m <= kPi / 3 + 1e-15);
    CHECK(triangle_min_angle(c, a, b) == m);
    CHECK(triangle_min_angle(b, a, c) == m);
  }
}
