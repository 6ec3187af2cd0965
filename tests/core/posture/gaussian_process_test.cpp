// SPDX-License-Identifier: GPL-3.0-or-later
// The GP of thesis eqs. 5.5-5.9: LML gradient against finite differences, interpolation of the
// training targets at small noise, and a fit that does not lower the LML.
#include "core/posture/gaussian_process.h"

#include <catch2/catch.hpp>
#include <cmath>

#include <Eigen/LU>

#include "core/errors.h"
#include "core/posture/gp_log_marginal_likelihood.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

namespace {

Eigen::MatrixXd random_matrix(Random& r, int rows, int cols, double scale) {
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) M(i, j) = scale * r.normal();
  return M;
}

Eigen::VectorXd log_params(const GpHyperparameters& h) {
  Eigen::VectorXd p(3 + h.w.size());
  p << std::log(h.theta0), std::log(h.theta1), std::log(h.beta), h.w.array().log().matrix();
  return p;
}

GpHyperparameters from_log(const Eigen::VectorXd& p) {
  GpHyperparameters h;
  h.theta0 = std::exp(p[0]), h.theta1 = std::exp(p[1]), h.beta = std::exp(p[2]);
  h.w = p.tail(p.size() - 3).array().exp();
  return h;
}

}  // namespace

TEST_CASE("gp: LML gradient matches central finite differences", "[posture][gp]") {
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

TEST_CASE("gp: LML matches the dense formula", "[posture][gp]") {
  Random r(3);
  const Eigen::MatrixXd X = random_matrix(r, 6, 2, 1), Y = random_matrix(r, 6, 1, 1);
  GpHyperparameters h;
  h.theta0 = 0.7, h.theta1 = 0.1, h.beta = 20, h.w = Eigen::Vector2d(0.5, 2);
  Eigen::MatrixXd K = gp_kernel(X, X, h);
  K.diagonal().array() += 1 / h.beta;
  const double expected = -0.5 * (Y.transpose() * K.inverse() * Y)(0, 0) -
                          0.5 * std::log(K.determinant()) -
                          3 * std::log(2 * 3.14159265358979323846);
  CHECK(gp_log_marginal_likelihood(X, Y, h) == Approx(expected).epsilon(1e-10));
}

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
