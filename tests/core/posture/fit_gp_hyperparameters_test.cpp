// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/fit_gp_hyperparameters.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/posture/gp_log_marginal_likelihood.h"
#include "gp_test_support.h"

using Catch::Detail::Approx;
using namespace morphkit;
using test::from_log;
using test::random_matrix;

namespace {

// Smooth targets of the first input, 1 mm of noise; the second input is irrelevant.
void smooth_data(Random& r, int n, Eigen::MatrixXd& X, Eigen::MatrixXd& Y) {
  X = random_matrix(r, n, 2, 0.5);
  Y.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    Y(i, 0) = 0.05 * std::sin(3 * X(i, 0)) + 0.001 * r.normal();
    Y(i, 1) = 0.02 * X(i, 0) + 0.001 * r.normal();
  }
}

}  // namespace

TEST_CASE("fit gp hyperparameters: ARD raises the LML from the start and stays in bounds",
          "[posture][gp]") {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Random r(seed);
    Eigen::MatrixXd X, Y;
    smooth_data(r, 30, X, Y);
    Eigen::VectorXd start(5);
    start << std::log(1e-3), std::log(1e-6), std::log(1e4), 0, 0;
    const GpHyperparameterFit fit = fit_gp_hyperparameters(X, Y, start);
    INFO("seed " << seed);
    CHECK(fit.log_likelihood == Approx(gp_log_marginal_likelihood(X, Y, fit.h)).epsilon(1e-12));
    CHECK(fit.log_likelihood >= gp_log_marginal_likelihood(X, Y, from_log(start)));
    CHECK(fit.iterations >= 1);
    CHECK(fit.iterations <= GpFitOptions{}.max_iterations);
    CHECK(fit.h.theta0 >= 1e-10 * (1 - 1e-12));
    CHECK(fit.h.theta0 <= 10 * (1 + 1e-12));
    CHECK(fit.h.beta >= 1 - 1e-12);
    CHECK(fit.h.beta <= 1e8 * (1 + 1e-12));
    REQUIRE(fit.h.w.size() == 2);
    // The relevant input gets the shorter length scale (the larger weight).
    CHECK(fit.h.w[0] > fit.h.w[1]);
  }
}

TEST_CASE("fit gp hyperparameters: one shared weight, start clamped into the box",
          "[posture][gp]") {
  Random r(7);
  Eigen::MatrixXd X, Y;
  smooth_data(r, 25, X, Y);
  Eigen::VectorXd start(4);
  start << std::log(1e3), std::log(1e-20), std::log(1e4), std::log(2.0);  // theta0, theta1 outside
  const GpHyperparameterFit fit = fit_gp_hyperparameters(X, Y, start);
  REQUIRE(fit.h.w.size() == 2);
  CHECK(fit.h.w[0] == fit.h.w[1]);
  Eigen::VectorXd clamped = start;
  clamped[0] = std::log(10.0), clamped[1] = std::log(1e-10);
  GpHyperparameters at_start = from_log(clamped.head(3));
  at_start.w = Eigen::VectorXd::Constant(2, 2.0);
  CHECK(fit.log_likelihood >= gp_log_marginal_likelihood(X, Y, at_start));
  // No iterations allowed: the start itself (clamped) is the best point seen.
  GpFitOptions none;
  none.max_iterations = 1;
  const GpHyperparameterFit one = fit_gp_hyperparameters(X, Y, start, none);
  CHECK(one.log_likelihood >= gp_log_marginal_likelihood(X, Y, at_start));
  CHECK(one.iterations <= 1);
}

TEST_CASE("fit gp hyperparameters: bad shapes throw", "[posture][gp]") {
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(5, 3), Y = Eigen::MatrixXd::Random(5, 1);
  CHECK_THROWS_AS(fit_gp_hyperparameters(X, Y, Eigen::VectorXd::Zero(5)), InvalidInput);
  CHECK_THROWS_AS(fit_gp_hyperparameters(X, Eigen::MatrixXd::Zero(4, 1), Eigen::VectorXd::Zero(6)),
                  InvalidInput);
  CHECK_THROWS_AS(fit_gp_hyperparameters(Eigen::MatrixXd(0, 3), Eigen::MatrixXd(0, 1),
                                         Eigen::VectorXd::Zero(6)),
                  InvalidInput);
}
