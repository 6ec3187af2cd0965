// SPDX-License-Identifier: GPL-3.0-or-later
// Posture budgeting (thesis 5.1.2): redundant samples go, informative ones stay.
#include "core/posture/posture_budget.h"

#include <catch2/catch.hpp>

#include "core/posture/random.h"

using namespace morphkit;

namespace {
GaussianProcess dense_line(int n) {
  Eigen::MatrixXd X(n, 1), Y(n, 3);
  for (int i = 0; i < n; ++i) {
    X(i, 0) = i / (n - 1.0);
    Y.row(i) << 0.02 * X(i, 0), -0.01, 0.01 * X(i, 0) * X(i, 0);
  }
  GpHyperparameters h;
  h.theta0 = 1e-3, h.theta1 = 1e-4, h.beta = 1e6, h.w = Eigen::VectorXd::Constant(1, 4.0);
  return GaussianProcess(X, Y, h);
}
}  // namespace

TEST_CASE("budget: threshold 0 keeps every sample", "[posture][budget]") {
  CHECK(posture_budget(dense_line(30), 0).size() == 30);
}

TEST_CASE("budget: a densely sampled smooth function is pruned, its ends kept",
          "[posture][budget]") {
  const GaussianProcess gp = dense_line(60);
  const std::vector<int> kept = posture_budget(gp, 0.5);
  CHECK(kept.size() < 40);
  CHECK(kept.size() >= 2);
  CHECK(std::is_sorted(kept.begin(), kept.end()));
  // What remains still predicts the dropped samples.
  const GpHyperparameters& h = gp.hyperparameters();
  Eigen::MatrixXd X(kept.size(), 1), Y(kept.size(), 3);
  for (std::size_t i = 0; i < kept.size(); ++i)
    X.row(i) = gp.inputs().row(kept[i]), Y.row(i) = gp.targets().row(kept[i]);
  const GaussianProcess small(X, Y, h);
  for (Eigen::Index i = 0; i < gp.inputs().rows(); ++i) {
    Eigen::RowVectorXd mean;
    small.predict(gp.inputs().row(i), &mean, nullptr);
    CHECK((mean - gp.targets().row(i)).norm() < 1e-3);
  }
}

TEST_CASE("budget: an isolated sample far from the others is kept", "[posture][budget]") {
  Eigen::MatrixXd X(21, 1), Y(21, 3);
  for (int i = 0; i < 20; ++i) X(i, 0) = i * 0.01, Y.row(i) << 0.01, 0, 0;
  X(20, 0) = 3, Y.row(20) << -0.05, 0.05, 0.02;
  GpHyperparameters h;
  h.theta0 = 1e-3, h.theta1 = 1e-4, h.beta = 1e6, h.w = Eigen::VectorXd::Constant(1, 10.0);
  const std::vector<int> kept = posture_budget(GaussianProcess(X, Y, h), 0.5);
  CHECK(kept.back() == 20);
  CHECK(kept.size() < 21);
}
