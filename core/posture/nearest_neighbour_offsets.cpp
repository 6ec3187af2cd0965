// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/nearest_neighbour_offsets.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/errors.h"

namespace morphkit {

NearestNeighbourOffsets::NearestNeighbourOffsets(Eigen::MatrixXd X, Eigen::MatrixXd Y, int k)
    : X_(std::move(X)), Y_(std::move(Y)), k_(k) {
  if (X_.rows() < 1 || Y_.rows() != X_.rows() || k_ < 1) {
    throw InvalidInput("NearestNeighbourOffsets: needs n >= 1 matching samples and k >= 1");
  }
  mean_ = Y_.colwise().mean();
}

Eigen::RowVectorXd NearestNeighbourOffsets::predict(const Eigen::RowVectorXd& x) const {
  const int n = static_cast<int>(X_.rows());
  if (x.size() != X_.cols()) throw InvalidInput("NearestNeighbourOffsets: wrong feature size");
  if (k_ >= n) return mean_;
  const Eigen::VectorXd d2 = (X_.rowwise() - x).rowwise().squaredNorm();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::nth_element(order.begin(), order.begin() + (k_ - 1), order.end(),
                   [&](int a, int b) { return d2[a] < d2[b] || (d2[a] == d2[b] && a < b); });
  Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(Y_.cols());
  for (int i = 0; i < k_; ++i) sum += Y_.row(order[i]);
  return sum / k_;
}

}  // namespace morphkit
