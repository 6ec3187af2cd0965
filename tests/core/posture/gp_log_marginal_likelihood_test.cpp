// SPDX-License-Identifier: GPL-3.0-or-later
// Eq. 5.6 and its analytic gradient: finite differences, the dense formula, invariances.
#include "core/posture/gp_log_marginal_likelihood.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "gp_test_support.h"

using Catch::Detail::Approx;
using namespace morphkit;
using test::from_log;
using test::log_params;
using test::random_matrix;

TEST_CASE("gp log marginal likelihood: gradient matches central finite differences",
          "[posture][gp]") {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Random r(seed);
    const int n = 5 + static_cast<int>(seed) * 3, d = 1 + static_cast<int>(seed % 4);
    const Eigen::MatrixXd X = random_matrix(r, n, d, 0.3), Y = random_matrix(r, n, 3, 0.05);
    GpHyperparameters h;
    h.theta0 = r.uniform(0.001, 0.05), h.theta1 = r.uniform(1e-4, 1e-2),
    h.beta = r.uniform(100, 5000);
    h.w.resize(d);
    for (int k = 0; k < d; ++k) h.w[k] = r.uniform(1, 20);
    Eigen::VectorXd g;
    gp_log_marginal_likelihood(X, Y, h, &g);
    const Eigen::VectorXd p = log_params(h);
    for (Eigen::Index k = 0; k < p.size(); ++k) {
      const double e = 1e-5;
      Eigen::VectorXd a = p, b = p;
      a[k] += e, b[k] -= e;
      const double fd = (gp_log_marginal_likelihood(X, Y, from_log(a)) -
                         gp_log_marginal_likelihood(X, Y, from_log(b))) /
                        (2 * e);
      INFO("seed " << seed << ", parameter " << k);
      CHECK(g[k] == Approx(fd).epsilon(1e-5).margin(1e-6));
    }
  }
}

TEST_CASE("gp log marginal likelihood: matches the dense formula", "[posture][gp]") {
  Random r(3);
  const Eigen::MatrixXd X = random_matrix(r, 6, 2, 1), Y = random_matrix(r, 6, 1, 1);
  GpHyperparameters h;
  h.theta0 = 0.7, h.theta1 = 0.1, h.beta = 20, h.w = Eigen::Vector2d(0.5, 2);
  Eigen::MatrixXd K = gp_kernel(X, X, h);
  K.diagonal().array() += 1 / h.beta;
  const double expected = -0.5 * (Y.transpose() * K.inverse() * Y)(0, 0) -
                          0.5 * std::log(K.determinant()) - 3 * std::log(2 * kPi);
  CHECK(gp_log_marginal_likelihood(X, Y, h) == Approx(expected).epsilon(1e-10));
}

TEST_CASE("gp log marginal likelihood: output columns add, translation changes nothing",
          "[posture][gp]") {
  Random r(4);
  const Eigen::MatrixXd X = random_matrix(r, 12, 3, 0.4), Y = random_matrix(r, 12, 2, 0.1);
  GpHyperparameters h;
  h.theta0 = 0.02, h.theta1 = 0.001, h.beta = 500, h.w = Eigen::Vector3d(3, 8, 1);
  Eigen::VectorXd g, g0, g1;
  const double both = gp_log_marginal_likelihood(X, Y, h, &g);
  const double a = gp_log_marginal_likelihood(X, Y.col(0), h, &g0);
  const double b = gp_log_marginal_likelihood(X, Y.col(1), h, &g1);
  CHECK(both == Approx(a + b).epsilon(1e-12));
  CHECK((g - g0 - g1).norm() < 1e-9 * g.norm());
  // The kernel depends on differences of inputs only.
  const Eigen::MatrixXd moved = X.rowwise() + Eigen::RowVector3d(5, -3, 0.5);
  CHECK(gp_log_marginal_likelihood(moved, Y, h) == Approx(both).epsilon(1e-10));
  // Without the gradient the value is the same.
  CHECK(gp_log_marginal_likelihood(X, Y, h) == both);
}

TEST_CASE("gp log marginal likelihood: bad shapes and a singular covariance throw",
          "[posture][gp]") {
  GpHyperparameters h;
  h.w = Eigen::VectorXd::Ones(2);
  CHECK_THROWS_AS(
      gp_log_marginal_likelihood(Eigen::MatrixXd::Zero(3, 2), Eigen::MatrixXd::Zero(4, 1), h),
      InvalidInput);
  CHECK_THROWS_AS(
      gp_log_marginal_likelihood(Eigen::MatrixXd::Zero(3, 3), Eigen::MatrixXd::Zero(3, 1), h),
      InvalidInput);
  CHECK_THROWS_AS(
      gp_log_marginal_likelihood(Eigen::MatrixXd::Zero(0, 2), Eigen::MatrixXd::Zero(0, 1), h),
      InvalidInput);
  // Two equal inputs without noise: K is singular.
  h.beta = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(
      gp_log_marginal_likelihood(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Ones(2, 1), h),
      SolverError);
}
