// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include "core/posture/skeleton.h"

namespace morphkit {

/// Metres per unit of the two tracking-state features of joint_features(): far beyond the
/// length scales of the local models (centimetres to decimetres), so that samples of another
/// tracking situation hardly take part in a prediction.
constexpr double kStateFeatureScale = 1.0;

/// The GP input of joint `joint`: thesis 5.2.1's x^i = (x~^i, N(x~^i)), its position followed by
/// those of its bone neighbours (bone_neighbours() order), taken from a normalised and retargeted
/// frame, then two features of the tracking states, times kStateFeatureScale: 1 if the joint is
/// inferred (state 1), else 0; and the fraction of the frame's joints that are inferred. A
/// Kinect v1 seen from behind swaps left and right and reports the limbs as inferred: after
/// normalisation the swapped frame looks like a frame seen from the front, and only the states
/// tell the two apart. A not-tracked joint (state 0) counts as tracked here: posture-correct
/// fills it from its neighbours' bones (PostureCorrector), not with a Kinect guess.
/// Length 3 * (1 + #neighbours) + 2.
Eigen::RowVectorXd joint_features(const Skeleton& s, const JointStates& states, int joint);

/// The length of joint_features(s, states, joint).
int joint_feature_dimension(int joint);

/// Whether features `x` (from joint_features()) are those of an inferred joint.
bool joint_features_inferred(const Eigen::RowVectorXd& x);

}  // namespace morphkit
