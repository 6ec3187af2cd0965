// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/kmeans.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/posture/random.h"

using namespace morphkit;

namespace {
Eigen::MatrixXd blobs(std::uint64_t seed, int per, int k) {
  Random r(seed);
  Eigen::MatrixXd X(per * k, 3);
  for (int c = 0; c < k; ++c)
    for (int i = 0; i < per; ++i)
      for (int d = 0; d < 3; ++d) X(c * per + i, d) = 5.0 * c * (d == 0) + 0.2 * r.normal();
  return X;
}
}  // namespace

TEST_CASE("kmeans: deterministic for a seed", "[posture][kmeans]") {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Eigen::MatrixXd X = blobs(seed, 30, 5);
    KMeansOptions o;
    o.seed = seed;
    const KMeansResult a = kmeans(X, 7, o), b = kmeans(X, 7, o);
    CHECK(a.labels == b.labels);
    CHECK(a.centres == b.centres);
  }
}

TEST_CASE("kmeans: separated blobs are found, no cluster empty, labels nearest",
          "[posture][kmeans]") {
  const Eigen::MatrixXd X = blobs(4, 40, 4);
  const KMeansResult r = kmeans(X, 4);
  std::vector<int> count(4, 0);
  for (int l : r.labels) ++count[l];
  for (int c : count) CHECK(c == 40);
  for (int i = 0; i < X.rows(); ++i) {
    Eigen::Index best;
    (r.centres.rowwise() - X.row(i)).rowwise().squaredNorm().minCoeff(&best);
    CHECK(best == r.labels[i]);
  }
}

TEST_CASE("kmeans: k larger than n is InvalidInput; k = n gives singletons", "[posture][kmeans]") {
  const Eigen::MatrixXd X = blobs(2, 3, 2);
  CHECK_THROWS_AS(kmeans(X, 7), InvalidInput);
  const KMeansResult r = kmeans(X, 6);
  std::vector<int> count(6, 0);
  for (int l : r.labels) ++count[l];
  for (int c : count) CHECK(c == 1);
}
