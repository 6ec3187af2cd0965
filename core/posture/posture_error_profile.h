// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/posture/skeleton.h"

namespace morphkit {

/// The reconstruction error of thesis eq. 5.23 broken down, metres.
struct PostureErrorProfile {
  double overall = 0;  ///< eq. 5.23: joint distance averaged over the 20 joints and T frames
  Eigen::Matrix<double, kJointCount, 1> joints;  ///< per joint, averaged over the frames
  std::vector<double> frames;                    ///< per frame, averaged over the joints
  /// The mean of a - b over every joint and frame (camera x, y, z): the part of the error that a
  /// constant translation explains, such as a sensor's depth bias (no single frame shows it).
  Eigen::RowVector3d mean_offset = Eigen::RowVector3d::Zero();
  double without_mean_offset = 0;  ///< eq. 5.23 of a - mean_offset against b
};

/// Eq. 5.23 overall, per joint and per frame, and the mean offset, between corresponding frames of
/// `a` and `b`.
/// @throws InvalidInput if the sequences differ in length or are empty.
PostureErrorProfile posture_error_profile(const std::vector<Skeleton>& a,
                                          const std::vector<Skeleton>& b);

}  // namespace morphkit
