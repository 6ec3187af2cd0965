// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/posture_model.h"

#include "core/errors.h"
#include "core/posture/joint_features.h"
#include "core/posture/normalisation.h"
#include "core/posture/retarget.h"

namespace morphkit {

Skeleton PostureModel::to_model_space(const Skeleton& kinect) const {
  return retarget(Normalisation::of(kinect).apply(kinect), bone_lengths(reference));
}

Skeleton PostureModel::correct_in_model_space(const Skeleton& kinect,
                                              const JointStates& states) const {
  if (joints.size() != static_cast<std::size_t>(kJointCount)) {
    throw InvalidInput("posture model has " + std::to_string(joints.size()) + " joints, not 20");
  }
  const Skeleton k = to_model_space(kinect);
  Skeleton c = k;
  for (int j = 0; j < kJointCount; ++j) {
    Eigen::RowVectorXd offset;
    joints[j].predict(joint_features(k, states, j), &offset, nullptr);
    c.row(j) += offset.head<3>();
  }
  return c;
}

}  // namespace morphkit
