// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/polygon.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/geometry/pi.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("signed area2: known polygons, sign by orientation", "[geometry]") {
  Points2 square(4, 2);
  square << 0, 0, 2, 0, 2, 2, 0, 2;
  CHECK(signed_area2(square) == 8);
  CHECK(signed_area2(square.colwise().reverse()) == -8);
  Points2 L(6, 2);
  L << 0, 0, 3, 0, 3, 1, 1, 1, 1, 2, 0, 2;
  CHECK(signed_area2(L) == 8);  // 3 + 1
  CHECK(signed_area2(Points2(0, 2)) == 0);
}

TEST_CASE("signed area2: invariant under translation and cyclic shift", "[geometry]") {
  Random r(37);
  for (int i = 0; i < 50; ++i) {
    const int n = 12;
    Points2 P(n, 2);
    for (int k = 0; k < n; ++k) {
      const double a = 2 * kPi * (k + r.uniform(0.1, 0.9)) / n, rad = r.uniform(0.5, 2);
      P.row(k) << rad * std::cos(a), rad * std::sin(a);
    }
    const double A = signed_area2(P);
    CHECK(A > 0);
    const Points2 moved = P.rowwise() + Eigen::RowVector2d(r.uniform(-50, 50), r.uniform(-50, 50));
    CHECK(signed_area2(moved) == Approx(A).epsilon(1e-10));
    Points2 shifted(n, 2);
    for (int k = 0; k < n; ++k) shifted.row(k) = P.row((k + 5) % n);
    CHECK(signed_area2(shifted) == Approx(A).epsilon(1e-12));
  }
}
