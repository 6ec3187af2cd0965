// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/rotation_matrix.h"

#include <catch2/catch.hpp>

#include "core/geometry/pi.h"

using Catch::Detail::Approx;

TEST_CASE("rotation_matrix: counter-clockwise, orthogonal, composes by adding angles",
          "[geometry]") {
  using morphkit::rotation_matrix;
  const Eigen::Vector2d x = rotation_matrix(morphkit::kPi / 2) * Eigen::Vector2d(1, 0);
  CHECK(x[0] == Approx(0).margin(1e-15));
  CHECK(x[1] == Approx(1));
  CHECK(rotation_matrix(0) == Eigen::Matrix2d::Identity());
  for (double a : {-2.5, 0.3, 1.7, 4.0}) {
    CHECK(
        (rotation_matrix(a).transpose() * rotation_matrix(a) - Eigen::Matrix2d::Identity()).norm() <
        1e-14);
    CHECK((rotation_matrix(a) * rotation_matrix(0.4) - rotation_matrix(a + 0.4)).norm() < 1e-14);
  }
}
