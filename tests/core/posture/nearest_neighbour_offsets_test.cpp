// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/nearest_neighbour_offsets.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/posture/random.h"

using namespace morphkit;

TEST_CASE("nearest neighbour offsets: k = 1 returns the sample, k >= n the mean", "[posture]") {
  Random r(2);
  Eigen::MatrixXd X(30, 4), Y(30, 3);
  for (int i = 0; i < 30; ++i) {
    for (int c = 0; c < 4; ++c) X(i, c) = r.normal();
    for (int c = 0; c < 3; ++c) Y(i, c) = r.normal();
  }
  const NearestNeighbourOffsets one(X, Y, 1), all(X, Y, 1000), five(X, Y, 5);
  for (int i = 0; i < 30; ++i) CHECK(one.predict(X.row(i)) == Y.row(i));
  CHECK((all.predict(X.row(0)) - Y.colwise().mean()).norm() < 1e-15);
  // k = 5: the mean of the five nearest by brute force.
  const Eigen::RowVectorXd q = X.row(3) * 0.9;
  std::vector<std::pair<double, int>> d;
  for (int i = 0; i < 30; ++i) d.push_back({(X.row(i) - q).squaredNorm(), i});
  std::sort(d.begin(), d.end());
  Eigen::RowVectorXd want = Eigen::RowVectorXd::Zero(3);
  for (int i = 0; i < 5; ++i) want += Y.row(d[i].second) / 5;
  CHECK((five.predict(q) - want).norm() < 1e-14);
  CHECK_THROWS_AS(NearestNeighbourOffsets(X, Y, 0), InvalidInput);
  CHECK_THROWS_AS(five.predict(Eigen::RowVectorXd::Zero(2)), InvalidInput);
}
