// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace morphkit {

struct KMeansOptions {
  int max_iterations = 100;  ///< Lloyd iterations at most; stops earlier when no label changes
  std::uint64_t seed =
      1;  ///< seeds the k-means++ choice of initial centres (core/posture/random.h)
};

struct KMeansResult {
  Eigen::MatrixXd centres;  ///< k by d
  std::vector<int> labels;  ///< per sample, in [0, k)
  int iterations = 0;
};

/// k-means (Lloyd) with k-means++ seeding, as used by Algorithm 5.1 (kmeans(X^i, Q)).
/// Deterministic for a seed. No cluster is left empty: an emptied cluster takes the sample
/// farthest from its centre.
/// @param X  n by d samples, finite.
/// @throws InvalidInput if k < 1 or n < k.
KMeansResult kmeans(const Eigen::MatrixXd& X, int k, const KMeansOptions& options = {});

}  // namespace morphkit
