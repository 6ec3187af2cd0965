// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// BVH motion capture as 20-joint Kinect skeletons (docs/formats.md, "BVH mocap").
#include <string>
#include <vector>

#include "formats/place_mocap_clip.h"
#include "formats/skeleton_csv.h"

namespace morphkit {

/// Placement (rate, distance, floor_y) as for every mocap clip: the subject's BVH forward (+z)
/// turned to face the camera (-z), its root's first-frame floor position moved to
/// (0, floor_y, distance).
struct BvhOptions : MocapPlacement {
  /// File units to metres; 0 picks the skeleton's own: 0.01 for Bandai-Namco (centimetres) and
  /// for a custom joint_map, 0.056444 for CMU (its ASF length unit, 1/0.45 inch).
  double scale = 0;
  /// BVH joint name per Kinect joint (SDK order; "<name>/End" is that joint's end site); empty
  /// uses the built-in map of the recognised skeleton (formats/json_joint_map.h reads one).
  std::vector<std::string> joint_map;
};

/// Reads a BVH file and maps its joints to the 20 Kinect joints with the built-in map of the
/// skeleton it recognises by joint names: the Bandai-Namco research dataset (Hips, Spine, Neck,
/// UpperArm_L, ..., Toes_R) or CMU (Hips, Chest, Neck, LeftShoulder, ..., RightToe). Kinect
/// hands are the end sites of the Bandai-Namco hand joints (the forearm extended by 30 % where
/// that end site sits on the wrist) and CMU's lhand / rhand.
/// @throws FormatError "<file>: line L: ..." for a malformed hierarchy or motion section, or
/// "<file>: unknown skeleton" when neither map applies.
SkeletonSequence read_bvh_skeletons(const std::string& path, const BvhOptions& options = {});

}  // namespace morphkit
