// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/posture/local_gp_mixture.h"
#include "core/posture/skeleton.h"

namespace morphkit {

struct PostureModelOptions {
  LocalGpMixtureOptions mixture;  ///< Q, S, L, budget, seed (defaults there)
  bool full = false;              ///< one full GP per joint (the baseline): Q = 1 and no S cap
  /// Updated by incremental learning (posture-correct --incremental): a joint may hold more than
  /// Q regions and a region more than S samples. Default false.
  bool incremental = false;
};

/// A trained posture model (written by posture-train, formats/json_gp_model.h): per joint, a
/// local GP mixture predicting the offset mocap - Kinect in normalised, retargeted space from the
/// features of joint_features().
struct PostureModel {
  PostureModelOptions options;
  /// Normalised reference skeleton, metres; its bone lengths (the mean of the training mocap) are
  /// the retargeting target of every frame.
  Skeleton reference = Skeleton::Zero();
  std::vector<LocalGpMixture> joints;  ///< kJointCount entries, SDK order

  /// A Kinect frame mapped into model space: normalised with its own transform, then retargeted
  /// to the reference bone lengths.
  Skeleton to_model_space(const Skeleton& kinect) const;

  /// The minimal correction (eq. 5.8 through the mixture, no temporal or reliability terms):
  /// model-space Kinect frame plus the predicted offset of each joint.
  /// @return the corrected frame in model space.
  Skeleton correct_in_model_space(const Skeleton& kinect, const JointStates& states) const;
};

}  // namespace morphkit
