// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/smoothstep.h"

#include <catch2/catch.hpp>

#include "core/posture/random.h"

using Catch::Detail::Approx;
using morphkit::smoothstep;

TEST_CASE("smoothstep: exact values and clamping", "[geometry]") {
  CHECK(smoothstep(0) == 0);
  CHECK(smoothstep(1) == 1);
  CHECK(smoothstep(0.5) == 0.5);
  CHECK(smoothstep(0.25) == 0.15625);  // 3/16 - 2/64
  CHECK(smoothstep(-3) == 0);
  CHECK(smoothstep(7) == 1);
}

TEST_CASE("smoothstep: monotone, symmetric, flat at both ends", "[geometry]") {
  morphkit::Random r(23);
  for (int i = 0; i < 500; ++i) {
    const double x = r.uniform(), y = r.uniform();
    CHECK(smoothstep(x) >= 0);
    CHECK(smoothstep(x) <= 1);
    if (x < y) CHECK(smoothstep(x) <= smoothstep(y));
    CHECK(smoothstep(1 - x) == Approx(1 - smoothstep(x)).margin(1e-15));
    // 3 x^2 - 2 x^3, whatever the evaluation order.
    CHECK(smoothstep(x) == Approx(3 * x * x - 2 * x * x * x).margin(1e-15));
  }
  const double h = 1e-6;
  CHECK(smoothstep(h) / h < 1e-5);
  CHECK((1 - smoothstep(1 - h)) / h < 1e-5);
}
