// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>

namespace morphkit {

/// The trivial baselines of posture-correct: the mean offset of the k training samples whose
/// features are nearest (Euclidean) to the query. k = 5 is the k-nearest-neighbour baseline;
/// k >= n is the per-joint mean offset of the whole training set. Ties keep the lower index.
class NearestNeighbourOffsets {
public:
  NearestNeighbourOffsets() = default;
  /// @param X  n >= 1 by d features; Y  n by m offsets; k >= 1.
  /// @throws InvalidInput on empty or mismatched shapes or k < 1.
  NearestNeighbourOffsets(Eigen::MatrixXd X, Eigen::MatrixXd Y, int k);

  /// The mean of the k nearest offsets, 1 by m; O(n d).
  Eigen::RowVectorXd predict(const Eigen::RowVectorXd& x) const;

private:
  Eigen::MatrixXd X_, Y_;
  Eigen::RowVectorXd mean_;  // all of Y, for k >= n
  int k_ = 1;
};

}  // namespace morphkit
