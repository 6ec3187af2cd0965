// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/posture/skeleton.h"

namespace morphkit {

/// Per-joint reliability in [0, 1], entry j for joint j.
using Reliability = Eigen::Matrix<double, kJointCount, 1>;

struct JointReliabilityOptions {
  double still = 0.01;  ///< metres: a displacement shorter than this has no direction (behaviour 1)
  double bone_tolerance = 0.3;  ///< relative bone-length change at which kinematics reaches 0
  double inferred = 0.5;  ///< tracking-state reliability of an inferred joint (tracked 1, not 0)
};

/// Joint reliability after Shum et al. 2013 (thesis 5.2.4), the product of three parts:
/// - behaviour: the cosine similarity of the joint's last two displacements, clamped to [0, 1],
///   1 when either is shorter than `still` or there are not two frames before;
/// - kinematics: 1 - max over the joint's bones of |l - l0| / l0 / bone_tolerance, clamped, with
///   l0 the calibrated bone lengths;
/// - tracking state: 1 tracked, `inferred`, 0 not tracked.
/// @param current, previous, before  camera-space frames t, t-1, t-2 (metres, all finite);
///                previous and before may be null (a first frame has nothing before it).
/// @param calibrated  bone lengths l0 (bone_lengths()), entries > 0 except the root.
Reliability joint_reliability(const Skeleton& current, const JointStates& states,
                              const Skeleton* previous, const Skeleton* before,
                              const BoneLengths& calibrated,
                              const JointReliabilityOptions& options = {});

}  // namespace morphkit
