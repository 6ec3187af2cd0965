// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/segment_distance.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("segment distance: perpendicular, beyond the ends, and a point segment", "[geometry]") {
  const Vec2 a(0, 0), b(4, 0);
  CHECK(segment_distance(Vec2(1, 3), a, b) == 3);
  CHECK(segment_distance(Vec2(-3, 4), a, b) == 5);
  CHECK(segment_distance(Vec2(7, -4), a, b) == 5);
  CHECK(segment_distance(Vec2(2, 0), a, b) == 0);
  CHECK(segment_distance(Vec2(4, 5), Vec2(1, 1), Vec2(1, 1)) == 5);
}

TEST_CASE("segment distance: symmetric in the ends, invariant under rigid motion", "[geometry]") {
  Random r(22);
  for (int i = 0; i < 200; ++i) {
    const Vec2 a(r.uniform(-3, 3), r.uniform(-3, 3)), b(r.uniform(-3, 3), r.uniform(-3, 3));
    const Vec2 p(r.uniform(-6, 6), r.uniform(-6, 6));
    const double d = segment_distance(p, a, b);
    CHECK(d == Approx(segment_distance(p, b, a)).margin(1e-12));
    CHECK(d <= std::min((p - a).norm(), (p - b).norm()) + 1e-12);
    // The distance to the infinite line is a lower bound.
    const double line = std::abs(cross2(b - a, p - a)) / (b - a).norm();
    CHECK(d >= line - 1e-12);
    const double phi = r.uniform(0, 6.2), c = std::cos(phi), s = std::sin(phi);
    auto move = [&](const Vec2& x) {
      return Vec2(c * x.x() - s * x.y() + 7, s * x.x() + c * x.y() - 2);
    };
    CHECK(segment_distance(move(p), move(a), move(b)) == Approx(d).margin(1e-9));
  }
}
