// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/edge_matrix.h"

#include <catch2/catch.hpp>

TEST_CASE("edge_matrix: columns are the edges from a, determinant twice the signed area",
          "[geometry]") {
  morphkit::Points2 V(3, 2);
  V << 1, 1, 4, 1, 1, 3;
  const Eigen::Matrix2d E = morphkit::edge_matrix(V, 0, 1, 2);
  CHECK(E(0, 0) == 3);
  CHECK(E(1, 0) == 0);
  CHECK(E(0, 1) == 0);
  CHECK(E(1, 1) == 2);
  CHECK(E.determinant() == 6);
  CHECK(morphkit::edge_matrix(V, 0, 2, 1).determinant() == -6);
}
