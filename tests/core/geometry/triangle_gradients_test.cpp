// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/triangle_gradients.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/posture/random.h"

using namespace morphkit;

TEST_CASE("triangle gradients: the unit right triangle", "[geometry]") {
  const Eigen::Matrix<double, 2, 3> G = triangle_gradients(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1));
  Eigen::Matrix<double, 2, 3> expected;
  expected << -1, 1, 0, -1, 0, 1;
  CHECK(G == expected);
}

TEST_CASE("triangle gradients: reproduce any affine map, columns sum to zero", "[geometry]") {
  Random r(24);
  for (int i = 0; i < 200; ++i) {
    Eigen::Matrix<double, 2, 3> P;
    for (int k = 0; k < 3; ++k) P.col(k) = Vec2(r.uniform(-5, 5), r.uniform(-5, 5));
    if (std::abs(orient2(P.col(0), P.col(1), P.col(2))) < 1e-3) continue;
    const Eigen::Matrix<double, 2, 3> G = triangle_gradients(P.col(0), P.col(1), P.col(2));
    CHECK(G.rowwise().sum().norm() < 1e-9 * G.norm());
    // The Jacobian of the map taking the triangle onto A P + t is A.
    Eigen::Matrix2d A;
    A << r.uniform(-2, 2), r.uniform(-2, 2), r.uniform(-2, 2), r.uniform(-2, 2);
    const Eigen::Matrix<double, 2, 3> Q = (A * P).colwise() + Vec2(r.uniform(), r.uniform());
    CHECK((Q * G.transpose() - A).norm() < 1e-9 * (1 + A.norm()) * (1 + G.norm()));
    // g_k . (p_j - p_i) is the change of basis function k along the edge: delta_kj - delta_ki.
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        CHECK(std::abs(G.col(k).dot(P.col(j) - P.col(0)) - ((k == j) - (k == 0))) < 1e-9);
  }
}

TEST_CASE("triangle gradients: a degenerate triangle is InvalidInput", "[geometry]") {
  CHECK_THROWS_AS(triangle_gradients(Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)), InvalidInput);
  CHECK_THROWS_AS(triangle_gradients(Vec2(1, 0), Vec2(1, 0), Vec2(0, 3)), InvalidInput);
}
