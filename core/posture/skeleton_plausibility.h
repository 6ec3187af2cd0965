// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <vector>

#include "core/posture/skeleton.h"

namespace morphkit {

/// How plausible a skeleton sequence is as a human motion, without ground truth. A frame whose
/// joint has a non-finite coordinate leaves that joint (and its bones) out of that frame.
struct SkeletonPlausibility {
  /// Per bone (entry j: joint j to its parent; 0 for the root): the coefficient of variation of
  /// its length over the frames (std / mean); a rigid body has 0.
  BoneLengths bone_variation = BoneLengths::Zero();
  double mean_bone_variation = 0;  ///< mean over the 19 bones
  /// Per left/right pair of kLeftRightBones: mean over frames of |l_L - l_R| / ((l_L + l_R) / 2).
  std::array<double, kLeftRightBones.size()> asymmetry{};
  double mean_asymmetry = 0;  ///< mean over the pairs
  /// Mean over frames t (with t - 1 and t + 1) and joints of |x(t+1) - 2 x(t) + x(t-1)|, metres:
  /// the acceleration per frame^2, which jitter dominates at 30 Hz.
  double jitter = 0;
  /// Mean over frames and joints of |x - x_raw|, metres (0 without a raw sequence): a correction
  /// should stay a correction.
  double displacement = 0;
  int frames = 0;
};

/// The figures of `s` (camera space, metres); `raw`, if given, is the input the sequence was
/// made from (displacement).
/// @throws InvalidInput if `s` is empty or `raw` has another frame count.
SkeletonPlausibility skeleton_plausibility(const std::vector<Skeleton>& s,
                                           const std::vector<Skeleton>* raw = nullptr);

}  // namespace morphkit
