// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/mean_loop_edge_length.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace morphkit;

TEST_CASE("mean_loop_edge_length: closed loops, every edge counted once", "[geometry]") {
  const std::vector<Vec2> P = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {2, 1}, {1, 2}};
  // A square of side 4 (four edges of 4) and a right triangle (1, 1, sqrt 2).
  CHECK(mean_loop_edge_length({{0, 1, 2, 3}}, P) == Approx(4));
  CHECK(mean_loop_edge_length({{0, 1, 2, 3}, {4, 5, 6}}, P) ==
        Approx((16 + 2 + std::sqrt(2.0)) / 7));
  CHECK(mean_loop_edge_length({{6, 5, 4}}, P) == Approx((2 + std::sqrt(2.0)) / 3));  // either way
  CHECK(mean_loop_edge_length({}, P) == 0.0);
}
