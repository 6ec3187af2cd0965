// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/compatible_corner_angle.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

using namespace morphkit;

TEST_CASE("compatible_corner_angle: known corners", "[geometry]") {
  CHECK(compatible_corner_angle(60, 60) == Approx(60));    // one equilateral triangle
  CHECK(compatible_corner_angle(90, 90) == Approx(45));    // one or two right isosceles
  CHECK(compatible_corner_angle(300, 300) == Approx(60));  // five equilateral triangles
  // A sharp corner against a flat one: one triangle at both, its third angle (180 - 170) / 2.
  CHECK(compatible_corner_angle(10, 170) == Approx(5));
  CHECK(compatible_corner_angle(90, 270) == Approx(30));  // k = 3: 30 and 90 degrees
}

TEST_CASE("compatible_corner_angle: symmetric and below either corner's own bound", "[geometry]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(1.0, 359.0);
  for (int i = 0; i < 200; ++i) {
    const double a = angle(rng), b = angle(rng);
    const double c = compatible_corner_angle(a, b);
    CHECK(c == compatible_corner_angle(b, a));
    CHECK(c > 0);
    CHECK(c <= std::min(compatible_corner_angle(a, a), compatible_corner_angle(b, b)) + 1e-12);
    CHECK(c <= 60 + 1e-12);
  }
}
