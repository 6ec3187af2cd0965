// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/mean_edge_length.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("mean edge length: a unit square in two triangles", "[geometry]") {
  Points2 V(4, 2);
  V << 0, 0, 1, 0, 1, 1, 0, 1;
  Triangles F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  // Edges 1, 1, sqrt 2 twice: the shared diagonal counts twice.
  CHECK(mean_edge_length(V, F) == Approx((4 + 2 * std::sqrt(2.0)) / 6).epsilon(1e-15));
}

TEST_CASE("mean edge length: scales with the mesh, throws on bad input", "[geometry]") {
  Random r(35);
  Points2 V(10, 2);
  for (int i = 0; i < 10; ++i) V.row(i) << r.uniform(), r.uniform();
  Triangles F(5, 3);
  F << 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 0, 3, 2, 5, 8;
  const double m = mean_edge_length(V, F);
  CHECK(mean_edge_length(4.0 * V, F) == Approx(4 * m).epsilon(1e-14));
  CHECK(mean_edge_length(V.rowwise() + Eigen::RowVector2d(3, -2), F) == Approx(m).epsilon(1e-12));
  CHECK_THROWS_AS(mean_edge_length(V, Triangles(0, 3)), InvalidInput);
  F(2, 1) = 10;
  CHECK_THROWS_AS(mean_edge_length(V, F), InvalidInput);
}
