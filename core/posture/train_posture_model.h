// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <functional>
#include <vector>

#include "core/posture/posture_model.h"

namespace morphkit {

struct JointTrainingStats {
  LocalGpMixtureStats mixture;
  double seconds = 0;  ///< wall time of this joint's training
};

/// Trains a PostureModel on paired frames (thesis 5.1-5.2, Algorithm 5.1): row i of `kinect`
/// (with its tracking states `states[i]`) pairs with row i of `mocap`, both in Kinect camera
/// space, metres. Each pair is normalised with
/// the Kinect frame's transform, both are retargeted to the reference bone lengths (the mean bone
/// lengths of the mocap frames), and joint j learns mocap_j - kinect_j from joint_features().
/// @param stats     if not null, receives kJointCount entries.
/// @param progress  optional, fraction of the joints done.
/// @throws InvalidInput if the counts differ or there are fewer frames than the model needs.
PostureModel train_posture_model(const std::vector<Skeleton>& kinect,
                                 const std::vector<JointStates>& states,
                                 const std::vector<Skeleton>& mocap,
                                 const PostureModelOptions& options,
                                 std::vector<JointTrainingStats>* stats = nullptr,
                                 const std::function<void(double)>& progress = {});

}  // namespace morphkit
