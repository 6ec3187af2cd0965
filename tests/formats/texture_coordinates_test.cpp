// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/texture_coordinates.h"

#include <catch2/catch.hpp>

#include "core/errors.h"

using namespace morphkit;

TEST_CASE("texture_coordinates: pixel centres map to texel centres, the frame to [0, 1]") {
  Points2 V(4, 2);
  V << 0, 0, 3, 1, -0.5, -0.5, 3.5, 1.5;  // a 4 x 2 frame: first and last pixel centres, corners
  const Points2 uv = texture_coordinates(V, 4, 2);
  CHECK(uv(0, 0) == 0.125);
  CHECK(uv(0, 1) == 0.25);
  CHECK(uv(1, 0) == 0.875);
  CHECK(uv(1, 1) == 0.75);
  CHECK(uv.row(2) == Eigen::RowVector2d(0, 0));
  CHECK(uv.row(3) == Eigen::RowVector2d(1, 1));
}

TEST_CASE("texture_coordinates: an empty frame is refused") {
  const Points2 V = Points2::Zero(1, 2);
  CHECK_THROWS_AS(texture_coordinates(V, 0, 2), InvalidInput);
  CHECK_THROWS_AS(texture_coordinates(V, 2, -1), InvalidInput);
}
