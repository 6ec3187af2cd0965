// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Text exports of depth-camera body trackers, one row per frame: time, then x y z confidence per
/// joint (docs/formats.md, "Kinect v2 and Azure Kinect joint rows").
#include <array>
#include <string>
#include <vector>

#include "formats/skeleton_csv.h"

namespace morphkit {

/// What one tracker's rows hold and how they become Kinect v1 joints.
struct JointRowsLayout {
  std::string tracker;              ///< for messages, e.g. "Kinect v2"
  std::vector<std::string> joints;  ///< the tracker's joints in column order
  /// The tracker joint (index into `joints`) for each Kinect v1 joint, SDK order.
  std::array<int, kJointCount> map{};
  double scale = 1;  ///< file units to metres
  /// Per axis, +1 or -1: the sign taking the tracker's camera axes to Kinect v1 camera space
  /// (x to the camera's left, y up, z away from the camera).
  std::array<double, 3> axis_sign{1, 1, 1};
  /// The tracking state (2, 1, 0) of each confidence value 0, 1, ...; others are refused.
  std::vector<int> state_of_confidence;
};

/// Reads rows of `time` (seconds, strictly increasing) then, per joint of the layout, `x y z
/// confidence`, separated by commas and/or white space. Empty lines and lines starting with `#`
/// are skipped, and so is a first line whose first field is not a number (a header). Frame
/// numbers are the row indices from 0.
/// @throws FormatError "<file>: line L: expected N fields, got M", "<file>: line L: column C
/// (<joint>_x): not a finite number: 'w'", "... (<joint>_confidence): confidence 5 is not one of
/// 0..K", "... (time): time 0.3 is not after the previous row's 0.3", or "no rows".
SkeletonSequence read_joint_rows(const std::string& path, const JointRowsLayout& layout);

}  // namespace morphkit
