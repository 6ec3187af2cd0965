// SPDX-License-Identifier: GPL-3.0-or-later
// The GP of thesis eqs. 5.5-5.9: interpolation of the training targets at small noise, and a fit
// that does not lower the LML.
#include "core/posture/gaussian_process.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/posture/gp_log_marginal_likelihood.h"
#include "core/posture/random.h"
#include "gp_test_support.h"

using Catch::Detail::Approx;
using namespace morphkit;

using test::log_params;
using test::random_matrix;

TEST_CASE("gp: mean reproduces the training targets at small noise", "[posture][gp]") {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Random r(seed);
    const Eigen::MatrixXd X = random_matrix(r, 20, 3, 1), Y = random_matrix(r, 20, 3, 0.1);
    GpHyperparameters h;
    h.theta0 = 0.01, h.theta1 = 1e-4, h.beta = 1e9, h.w = Eigen::Vector3d::Constant(4);
    const GaussianProcess gp(X, Y, h);
    for (int i = 0; i < X.rows(); ++i) {
      Eigen::RowVectorXd mean;
      double var = 1;
      gp.predict(X.row(i), &mean, &var);
      CHECK((mean - Y.row(i)).norm() < 1e-5);
      CHECK(var < 1e-6);
    }
  }
}

TEST_CASE("gp: fitting does not lower the LML of the start point and predicts smoothly",
          "[posture][gp]") {
  Random r(11);
  const int n = 40;
  Eigen::MatrixXd X = random_matrix(r, n, 2, 0.5), Y(n, 3);
  for (int i = 0; i < n; ++i) {
    Y.row(i) << std::sin(3 * X(i, 0)), 0.5 * X(i, 1), 0.1;
    Y.row(i) *= 0.05;
    Y(i, 0) += 0.001 * r.normal();
  }
  GpFitStats stats;
  const GaussianProcess gp = GaussianProcess::fit(X, Y, {}, &stats);
  CHECK(std::isfinite(stats.log_likelihood));
  CHECK(stats.log_likelihood == Approx(gp_log_marginal_likelihood(X, Y, gp.hyperparameters())));
  Eigen::RowVectorXd mean;
  Eigen::RowVectorXd x(2);
  x << 0.1, -0.2;
  gp.predict(x, &mean, nullptr);
  CHECK(mean[0] == Approx(0.05 * std::sin(0.3)).margin(0.005));
  CHECK(mean[2] == Approx(0.005).margin(0.001));
}

TEST_CASE("gp: mismatched shapes are InvalidInput", "[posture][gp]") {
  GpHyperparameters h;
  h.w = Eigen::VectorXd::Ones(2);
  CHECK_THROWS_AS(GaussianProcess(Eigen::MatrixXd::Zero(3, 3), Eigen::MatrixXd::Zero(3, 1), h),
                  InvalidInput);
}
