// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/joint_features.h"

namespace morphkit {

Eigen::RowVectorXd joint_features(const Skeleton& s, const JointStates& states, int joint) {
  const std::vector<int> neighbours = bone_neighbours(joint);
  Eigen::RowVectorXd x(joint_feature_dimension(joint));
  x.head<3>() = s.row(joint);
  for (std::size_t k = 0; k < neighbours.size(); ++k)
    x.segment<3>(3 * (k + 1)) = s.row(neighbours[k]);
  int inferred = 0;
  for (int j = 0; j < kJointCount; ++j) inferred += states[j] == 1;
  x.tail<2>() << kStateFeatureScale * (states[joint] == 1 ? 1.0 : 0.0),
      kStateFeatureScale * inferred / kJointCount;
  return x;
}

bool joint_features_inferred(const Eigen::RowVectorXd& x) {
  return x(x.size() - 2) > 0.5 * kStateFeatureScale;
}

int joint_feature_dimension(int joint) {
  return 3 * (1 + static_cast<int>(bone_neighbours(joint).size())) + 2;
}

}  // namespace morphkit
