// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/triangle_angles.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/geometry/pi.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("triangle angles: exact values of known triangles", "[geometry]") {
  const auto right = triangle_angles(Vec2(0, 0), Vec2(4, 0), Vec2(0, 3));
  CHECK(right[0] == kPi / 2);
  CHECK(right[1] == Approx(std::atan2(3.0, 4.0)).epsilon(1e-15));
  CHECK(right[2] == Approx(std::atan2(4.0, 3.0)).epsilon(1e-15));
  const auto equilateral = triangle_angles(Vec2(0, 0), Vec2(2, 0), Vec2(1, std::sqrt(3.0)));
  for (double a : equilateral) CHECK(a == Approx(kPi / 3).epsilon(1e-15));
  // A sliver keeps its tiny angle accurate (acos of a dot product would lose it).
  const auto sliver = triangle_angles(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 1e-12));
  CHECK(sliver[0] == Approx(2e-12).epsilon(1e-9));
  CHECK(sliver[2] == Approx(kPi - 4e-12).epsilon(1e-15));
}

TEST_CASE("triangle angles: sum to pi, invariant under order, orientation and similarity",
          "[geometry]") {
  Random r(11);
  for (int i = 0; i < 200; ++i) {
    const Vec2 a(r.uniform(-5, 5), r.uniform(-5, 5)), b(r.uniform(-5, 5), r.uniform(-5, 5)),
        c(r.uniform(-5, 5), r.uniform(-5, 5));
    const auto t = triangle_angles(a, b, c);
    CHECK(t[0] + t[1] + t[2] == Approx(kPi).epsilon(1e-12));
    for (double x : t) CHECK((x >= 0 && x <= kPi));
    // Reversed orientation: the same angle at each vertex, bit for bit.
    const auto reversed = triangle_angles(a, c, b);
    CHECK(reversed[0] == t[0]);
    CHECK(reversed[1] == t[2]);
    CHECK(reversed[2] == t[1]);
    const auto rotated = triangle_angles(b, c, a);
    CHECK(rotated[0] == t[1]);
    CHECK(rotated[2] == t[0]);
    // Rotation, scaling and translation keep the angles up to rounding.
    const double phi = r.uniform(0, 2 * kPi), s = r.uniform(0.1, 10);
    Eigen::Matrix2d R;
    R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
    const Vec2 shift(r.uniform(-100, 100), r.uniform(-100, 100));
    const auto moved = triangle_angles(s * R * a + shift, s * R * b + shift, s * R * c + shift);
    for (int k = 0; k < 3; ++k) CHECK(moved[k] == Approx(t[k]).margin(1e-9));
  }
}

TEST_CASE("triangle angles: degenerate triangles give 0 and pi", "[geometry]") {
  const auto flat = triangle_angles(Vec2(0, 0), Vec2(2, 0), Vec2(1, 0));
  CHECK(flat[0] == 0);
  CHECK(flat[1] == 0);
  CHECK(flat[2] == kPi);
  const auto point = triangle_angles(Vec2(1, 1), Vec2(1, 1), Vec2(1, 1));
  for (double a : point) CHECK(a == 0);
}
