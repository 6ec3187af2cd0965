// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/joint_reliability.h"

#include <algorithm>
#include <cmath>

namespace morphkit {

Reliability joint_reliability(const Skeleton& current, const JointStates& states,
                              const Skeleton* previous, const Skeleton* before,
                              const BoneLengths& calibrated, const JointReliabilityOptions& o) {
  const BoneLengths lengths = bone_lengths(current);
  Reliability r;
  for (int j = 0; j < kJointCount; ++j) {
    double behaviour = 1;
    if (previous && before) {
      const Eigen::RowVector3d a = previous->row(j) - before->row(j);
      const Eigen::RowVector3d b = current.row(j) - previous->row(j);
      if (a.norm() >= o.still && b.norm() >= o.still) {
        behaviour = std::clamp(a.dot(b) / (a.norm() * b.norm()), 0.0, 1.0);
      }
    }
    double change = 0;
    for (int n : bone_neighbours(j)) {
      const int bone = kJointParent[j] == n ? j : n;  // the bone is indexed by its child
      if (calibrated[bone] > 0) {
        change = std::max(change, std::abs(lengths[bone] - calibrated[bone]) / calibrated[bone]);
      }
    }
    const double kinematics = std::clamp(1 - change / o.bone_tolerance, 0.0, 1.0);
    const double tracking = states[j] == 2 ? 1.0 : states[j] == 1 ? o.inferred : 0.0;
    r[j] = behaviour * kinematics * tracking;
  }
  return r;
}

}  // namespace morphkit
