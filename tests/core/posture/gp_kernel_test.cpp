// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/gp_kernel.h"

#include <catch2/catch.hpp>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "gp_test_support.h"

using Catch::Detail::Approx;
using namespace morphkit;
using test::random_matrix;

TEST_CASE("gp kernel: eq. 5.5 on known points", "[posture][gp]") {
  GpHyperparameters h;
  h.theta0 = 2, h.theta1 = 0.5, h.w = Eigen::Vector2d(1, 4);
  Eigen::MatrixXd A(2, 2), B(1, 2);
  A << 0, 0, 1, 1;
  B << 1, 0;
  const Eigen::MatrixXd K = gp_kernel(A, B, h);
  REQUIRE(K.rows() == 2);
  REQUIRE(K.cols() == 1);
  CHECK(K(0, 0) == Approx(2 * std::exp(-0.5) + 0.5).epsilon(1e-14));  // d = (1, 0)
  CHECK(K(1, 0) == Approx(2 * std::exp(-2.0) + 0.5).epsilon(1e-14));  // d = (0, 1), w = 4
  // At zero distance theta0 + theta1 (the noise term is the caller's).
  CHECK(gp_kernel(B, B, h)(0, 0) == Approx(2.5).epsilon(1e-15));
}

TEST_CASE("gp kernel: symmetric, positive semi-definite, the direct formula", "[posture][gp]") {
  Random r(51);
  for (int trial = 0; trial < 10; ++trial) {
    const int d = 1 + trial % 4;
    const Eigen::MatrixXd X = random_matrix(r, 15, d, 0.5), Z = random_matrix(r, 4, d, 0.5);
    GpHyperparameters h;
    h.theta0 = r.uniform(0.1, 2), h.theta1 = r.uniform(0, 0.1);
    h.w.resize(d);
    for (int k = 0; k < d; ++k) h.w[k] = r.uniform(0.5, 10);
    const Eigen::MatrixXd K = gp_kernel(X, X, h);
    CHECK((K - K.transpose()).cwiseAbs().maxCoeff() < 1e-14);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K);
    CHECK(eig.eigenvalues().minCoeff() > -1e-10);
    const Eigen::MatrixXd C = gp_kernel(X, Z, h);
    for (int i = 0; i < X.rows(); ++i)
      for (int j = 0; j < Z.rows(); ++j) {
        const Eigen::ArrayXd diff = (X.row(i) - Z.row(j)).transpose().array();
        const double expected =
            h.theta0 * std::exp(-0.5 * (diff.square() * h.w.array()).sum()) + h.theta1;
        CHECK(C(i, j) == Approx(expected).epsilon(1e-10));
      }
    CHECK((gp_kernel(Z, X, h) - C.transpose()).cwiseAbs().maxCoeff() < 1e-14);
  }
}
