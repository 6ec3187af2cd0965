// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The ten body parts of self-occlusion morphing (thesis chapter 6): each triangle of a deformed
/// silhouette belongs to one part, and parts are drawn far to near.
#include <string_view>

namespace morphkit {

constexpr int kBodyPartCount = 10;

/// Body part indices, 0 .. kBodyPartCount - 1 ("left"/"right" are the person's, as in Kinect).
namespace body_part {
enum : int {
  torso = 0,
  head,
  upper_arm_left,
  forearm_left,
  upper_arm_right,
  forearm_right,
  thigh_left,
  shin_left,
  thigh_right,
  shin_right,
};
}  // namespace body_part

/// The body part of bone j (the segment kJointParent[j] -> j of skeleton.h), j in 1..19: the
/// Spine, ShoulderCenter, Shoulder and Hip bones make the torso; the hand and foot bones join the
/// forearm and shin, which they are too short to be told apart from in a silhouette.
/// @throws InvalidInput if j is not in 1..19.
int body_part_of_bone(int j);

/// snake_case name of a part ("forearm_right"). @throws InvalidInput if part is out of range.
std::string_view body_part_name(int part);

}  // namespace morphkit
