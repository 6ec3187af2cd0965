// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/joint_features.h"

namespace morphkit {

Eigen::RowVectorXd joint_features(const Skeleton& s, int joint) {
  const std::vector<int> neighbours = bone_neighbours(joint);
  Eigen::RowVectorXd x(3 * (1 + neighbours.size()));
  x.head<3>() = s.row(joint);
  for (std::size_t k = 0; k < neighbours.size(); ++k)
    x.segment<3>(3 * (k + 1)) = s.row(neighbours[k]);
  return x;
}

int joint_feature_dimension(int joint) {
  return 3 * (1 + static_cast<int>(bone_neighbours(joint).size()));
}

}  // namespace morphkit
