// SPDX-License-Identifier: GPL-3.0-or-later
// Incremental learning (thesis eqs. 5.15-5.17, Algorithm 5.2): appending samples one by one
// reproduces the batch Cholesky factorisation, and the mixture routes a sample to the most
// similar local model or starts a new one.
#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/posture/gaussian_process.h"
#include "core/posture/local_gp_mixture.h"
#include "core/posture/random.h"

using namespace morphkit;

namespace {

Eigen::MatrixXd random_matrix(Random& r, int rows, int cols, double scale) {
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) M(i, j) = scale * r.normal();
  return M;
}

GpHyperparameters random_hyperparameters(Random& r, int d) {
  GpHyperparameters h;
  h.theta0 = r.uniform(0.001, 0.05), h.theta1 = r.uniform(1e-4, 1e-2);
  h.beta = r.uniform(100, 5000);
  h.w.resize(d);
  for (int k = 0; k < d; ++k) h.w[k] = r.uniform(1, 20);
  return h;
}

}  // namespace

TEST_CASE("gp append: one by one equals the batch factorisation to 1e-10", "[posture][gp]") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Random r(seed);
    const int n = 10 + static_cast<int>(seed) * 3, d = 3 + static_cast<int>(seed % 13);
    const Eigen::MatrixXd X = random_matrix(r, n, d, 0.3), Y = random_matrix(r, n, 3, 0.05);
    const GpHyperparameters h = random_hyperparameters(r, d);
    GaussianProcess grown(X.topRows(1), Y.topRows(1), h);
    for (int i = 1; i < n; ++i) grown.append(X.row(i), Y.row(i));
    const GaussianProcess batch(X, Y, h);
    CHECK((grown.cholesky() - batch.cholesky()).cwiseAbs().maxCoeff() < 1e-10);
    CHECK((grown.alpha() - batch.alpha()).cwiseAbs().maxCoeff() <
          1e-10 * std::max(1.0, batch.alpha().cwiseAbs().maxCoeff()));
    CHECK(grown.inputs() == X);
    CHECK(grown.targets() == Y);
    Eigen::RowVectorXd ma, mb;
    double va = 0, vb = 0;
    const Eigen::RowVectorXd x = random_matrix(r, 1, d, 0.3);
    grown.predict(x, &ma, &va);
    batch.predict(x, &mb, &vb);
    CHECK((ma - mb).cwiseAbs().maxCoeff() < 1e-10);
    CHECK(std::abs(va - vb) < 1e-10);
  }
}

TEST_CASE("gp append: a wrong sample size is InvalidInput", "[posture][gp]") {
  Random r(3);
  GaussianProcess gp(random_matrix(r, 4, 3, 1), random_matrix(r, 4, 3, 1),
                     random_hyperparameters(r, 3));
  CHECK_THROWS_AS(gp.append(Eigen::RowVectorXd::Zero(2), Eigen::RowVectorXd::Zero(3)),
                  InvalidInput);
  CHECK_THROWS_AS(gp.append(Eigen::RowVectorXd::Zero(3), Eigen::RowVectorXd::Zero(1)),
                  InvalidInput);
}

TEST_CASE("mixture append: the most similar region grows, a far sample starts a region",
          "[posture][gp]") {
  Random r(5);
  std::vector<LocalGpMixture::Region> regions;
  for (int q = 0; q < 3; ++q) {
    Eigen::MatrixXd X = random_matrix(r, 8, 2, 0.05);
    X.col(0).array() += q;  // regions centred at x = 0, 1, 2
    GpHyperparameters h = random_hyperparameters(r, 2);
    h.w.setConstant(50);
    regions.push_back({X.colwise().mean(), GaussianProcess(X, random_matrix(r, 8, 3, 0.01), h)});
  }
  LocalGpMixture mixture(regions, 3);
  Eigen::RowVectorXd x(2), y = Eigen::RowVectorXd::Constant(3, 0.01);
  x << 1.02, 0.01;
  REQUIRE(mixture.append(x, y, 1e-3, 0) == 1);
  CHECK(mixture.regions()[1].gp.inputs().rows() == 9);
  CHECK((mixture.regions()[1].centre - mixture.regions()[1].gp.inputs().colwise().mean()).norm() <
        1e-15);
  CHECK(mixture.regions()[0].gp.inputs().rows() == 8);
  x << 1.0, 5.0;  // similarity exp(-1/2 50 25) everywhere: a new region centred at x
  REQUIRE(mixture.append(x, y, 1e-3, 0) == 3);
  CHECK(mixture.regions().size() == 4);
  CHECK(mixture.regions()[3].centre == x);
  Eigen::RowVectorXd mean;
  mixture.predict(x, &mean, nullptr);
  CHECK((mean - y).norm() < 0.01);
  x << 2.0, 0.0;
  CHECK(mixture.append(x, y, 1e-3, 8) == -1);  // region 2 is full at 8 samples
  CHECK(mixture.regions()[2].gp.inputs().rows() == 8);
}

TEST_CASE("mixture weights: eq. 5.10 similarity is the kernel of the centre distance",
          "[posture][gp]") {
  Random r(9);
  Eigen::MatrixXd X = random_matrix(r, 6, 2, 0.1);
  GpHyperparameters h = random_hyperparameters(r, 2);
  LocalGpMixture mixture(
      {{X.colwise().mean(), GaussianProcess(X, random_matrix(r, 6, 3, 0.01), h)}}, 1);
  const Eigen::RowVectorXd x = X.colwise().mean() + Eigen::RowVectorXd::Constant(2, 0.1);
  CHECK(mixture.similarity(0, x) ==
        Catch::Detail::Approx(std::exp(-0.5 * 0.01 * (h.w[0] + h.w[1]))));
  CHECK(mixture.similarity(0, X.colwise().mean()) == 1.0);
}
