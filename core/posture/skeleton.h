// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The Kinect v1 skeleton every posture tool shares: 20 joints in SDK order, their names as used
/// by the skeleton CSV (docs/formats.md), the bone tree, and the frame type.
#include <array>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace morphkit {

constexpr int kJointCount = 20;

/// Joint names in Kinect v1 SDK order; row j of a Skeleton is joint kJointNames[j].
inline constexpr std::array<std::string_view, kJointCount> kJointNames = {
    "HipCenter",  "Spine",     "ShoulderCenter", "Head",          "ShoulderLeft",
    "ElbowLeft",  "WristLeft", "HandLeft",       "ShoulderRight", "ElbowRight",
    "WristRight", "HandRight", "HipLeft",        "KneeLeft",      "AnkleLeft",
    "FootLeft",   "HipRight",  "KneeRight",      "AnkleRight",    "FootRight"};

/// Parent of each joint in the bone tree rooted at HipCenter (-1); parents precede children, so
/// one pass in index order visits every parent before its children.
inline constexpr std::array<int, kJointCount> kJointParent = {-1, 0,  1, 2,  2,  4,  5, 6,  2,  8,
                                                              9,  10, 0, 12, 13, 14, 0, 16, 17, 18};

/// One frame: #kJointCount by 3, row j = joint j, (x, y, z) in metres, Kinect camera space
/// (y up, z pointing away from the camera).
using Skeleton = Eigen::Matrix<double, kJointCount, 3>;

/// Per-joint tracking state of a Kinect frame: 2 tracked, 1 inferred, 0 not tracked.
using JointStates = Eigen::Matrix<int, kJointCount, 1>;

/// Bone lengths: entry j is |joint j - parent j| in metres, 0 for the root.
using BoneLengths = Eigen::Matrix<double, kJointCount, 1>;

/// The left/right pairs of joints (left joint, right joint), ShoulderLeft/Right ... FootLeft/Right;
/// also the pairs of bones ending at them.
inline constexpr std::array<std::pair<int, int>, 8> kLeftRightBones = {
    {{4, 8}, {5, 9}, {6, 10}, {7, 11}, {12, 16}, {13, 17}, {14, 18}, {15, 19}}};

/// The index of the joint called `name`, or -1 if there is none.
inline int joint_index(std::string_view name) {
  for (int j = 0; j < kJointCount; ++j) {
    if (kJointNames[j] == name) return j;
  }
  return -1;
}

/// The bone neighbours of joint j: its parent (if any), then its children in index order.
inline std::vector<int> bone_neighbours(int j) {
  std::vector<int> n;
  if (kJointParent[j] >= 0) n.push_back(kJointParent[j]);
  for (int c = 0; c < kJointCount; ++c) {
    if (kJointParent[c] == j) n.push_back(c);
  }
  return n;
}

/// The bone lengths of one frame.
inline BoneLengths bone_lengths(const Skeleton& s) {
  BoneLengths l = BoneLengths::Zero();
  for (int j = 1; j < kJointCount; ++j) l[j] = (s.row(j) - s.row(kJointParent[j])).norm();
  return l;
}

}  // namespace morphkit
