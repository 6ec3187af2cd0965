// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/kinect_recording.h"

#include <algorithm>

#include "formats/format_error.h"
#include "formats/joint_rows.h"
#include "formats/json_kinect_joint_map.h"
#include "formats/msr_action3d_skeletons.h"
#include "formats/utkinect_skeletons.h"

namespace morphkit {
namespace {

// Kinect v2 (JointType order, 25 joints), metres, the Kinect v1 camera axes; the confidence
// column is the TrackingState: 0 NotTracked, 1 Inferred, 2 Tracked.
JointRowsLayout kinect2_layout() {
  JointRowsLayout l;
  l.tracker = "Kinect v2";
  l.joints = {"SpineBase",     "SpineMid",    "Neck",      "Head",          "ShoulderLeft",
              "ElbowLeft",     "WristLeft",   "HandLeft",  "ShoulderRight", "ElbowRight",
              "WristRight",    "HandRight",   "HipLeft",   "KneeLeft",      "AnkleLeft",
              "FootLeft",      "HipRight",    "KneeRight", "AnkleRight",    "FootRight",
              "SpineShoulder", "HandTipLeft", "ThumbLeft", "HandTipRight",  "ThumbRight"};
  l.map = {0, 1, 20, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19};
  l.state_of_confidence = {0, 1, 2};
  return l;
}

// Azure Kinect body tracking (k4abt_joint_id_t order, 32 joints), millimetres in the depth
// camera's axes (x right, y down, z forward: x and y are negated); the confidence column is the
// k4abt confidence level: 0 none, 1 low (occluded, predicted), 2 medium, 3 high.
JointRowsLayout azure_layout() {
  JointRowsLayout l;
  l.tracker = "Azure Kinect";
  l.joints = {"Pelvis",       "SpineNavel",    "SpineChest",    "Neck",       "ClavicleLeft",
              "ShoulderLeft", "ElbowLeft",     "WristLeft",     "HandLeft",   "HandTipLeft",
              "ThumbLeft",    "ClavicleRight", "ShoulderRight", "ElbowRight", "WristRight",
              "HandRight",    "HandTipRight",  "ThumbRight",    "HipLeft",    "KneeLeft",
              "AnkleLeft",    "FootLeft",      "HipRight",      "KneeRight",  "AnkleRight",
              "FootRight",    "Head",          "Nose",          "EyeLeft",    "EarLeft",
              "EyeRight",     "EarRight"};
  l.map = {0, 1, 3, 26, 5, 6, 7, 8, 12, 13, 14, 15, 18, 19, 20, 21, 22, 23, 24, 25};
  l.scale = 0.001;
  l.axis_sign = {-1, -1, 1};
  l.state_of_confidence = {0, 1, 2, 2};
  return l;
}

void apply_joint_map(const std::string& path, const std::string& from, JointRowsLayout& layout) {
  const KinectJointMap map = read_kinect_joint_map_json(path);
  if (!map.from.empty() && map.from != from) {
    throw FormatError(map.file, "from: the map is for '" + map.from + "', not '" + from + "'");
  }
  for (const KinectJointMapEntry& e : map.joints) {
    const auto it = std::find(layout.joints.begin(), layout.joints.end(), e.source);
    if (it == layout.joints.end()) {
      throw FormatError(map.file, "line " + std::to_string(e.line) + ", column " +
                                      std::to_string(e.column) + ": joints." +
                                      std::string(kJointNames[e.kinect]) + ": no " +
                                      layout.tracker + " joint '" + e.source + "'");
    }
    layout.map[e.kinect] = static_cast<int>(it - layout.joints.begin());
  }
}

}  // namespace

SkeletonSequence read_kinect_recording(const std::string& path, const KinectRecordingOptions& o) {
  const bool rows = o.from == "kinect2" || o.from == "azure";
  if (!rows && o.from != "utkinect" && o.from != "msr-action3d") {
    throw FormatError(path, "unknown recording format '" + o.from +
                                "' (known: utkinect, msr-action3d, kinect2, azure)");
  }
  if (!rows && !o.joint_map.empty()) {
    throw FormatError(o.joint_map, "a joint map applies to kinect2 and azure recordings only");
  }
  if (o.from == "utkinect") {
    UtkinectOptions u;
    u.increasing = true;
    if (o.rate > 0) u.rate = o.rate;
    return read_utkinect_skeletons(path, u);
  }
  if (o.from == "msr-action3d") return read_msr_action3d_skeletons(path, o.rate > 0 ? o.rate : 15);
  JointRowsLayout layout = o.from == "kinect2" ? kinect2_layout() : azure_layout();
  if (!o.joint_map.empty()) apply_joint_map(o.joint_map, o.from, layout);
  return read_joint_rows(path, layout);
}

}  // namespace morphkit
