// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include "core/posture/skeleton.h"

namespace morphkit {

/// The GP input of joint `joint` (thesis 5.2.1, x^i = (x~^i, N(x~^i))): its position followed by
/// those of its bone neighbours (bone_neighbours() order), taken from a normalised and retargeted
/// frame. Length 3 * (1 + #neighbours), metres.
Eigen::RowVectorXd joint_features(const Skeleton& s, int joint);

/// The length of joint_features(s, joint).
int joint_feature_dimension(int joint);

}  // namespace morphkit
