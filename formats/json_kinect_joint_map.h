// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Joint maps of depth-camera trackers onto the Kinect v1 joints (docs/formats.md, "Kinect joint
/// map JSON", input of skeleton-convert --joint-map).
#include <string>
#include <vector>

namespace morphkit {

/// One entry of a joint map: Kinect v1 joint `kinect` (SDK index) is the tracker's `source`
/// joint; `line` and `column` (1-based) locate the source name in the file, for messages.
struct KinectJointMapEntry {
  int kinect = 0;
  std::string source;
  int line = 0, column = 0;
};

/// A joint map file: which tracker it is for ("" when it does not say) and its entries.
struct KinectJointMap {
  std::string file;  ///< the file read, as named in messages
  std::string from;  ///< the `from` member: kinect2, azure, or "" when absent
  std::vector<KinectJointMapEntry> joints;
};

/// Reads `{"type": "kinect_joint_map", "version": 1, "from": "kinect2", "joints": {"Spine":
/// "SpineMid", ...}}`: some or all of the 20 Kinect v1 joints, each to a tracker joint name
/// (checked by the reader of the recording, which knows the tracker's joints).
/// @throws FormatError "<file>: line L, column C: joints.<name>: unknown Kinect joint" for a key
/// that is not a Kinect v1 joint, or naming the JSON path for a wrong type, version or value.
KinectJointMap read_kinect_joint_map_json(const std::string& path);

}  // namespace morphkit
