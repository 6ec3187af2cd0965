// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Real depth-camera skeleton recordings as Kinect v1 skeleton sequences (docs/formats.md,
/// "Kinect recordings", input of skeleton-convert).
#include <string>

#include "formats/skeleton_csv.h"

namespace morphkit {

struct KinectRecordingOptions {
  /// The recording's format: "utkinect", "msr-action3d", "kinect2" or "azure".
  std::string from;
  /// A joint map JSON (formats/json_kinect_joint_map.h) overriding entries of the built-in map;
  /// kinect2 and azure only. Empty: the built-in map.
  std::string joint_map;
  /// Frames per second of the formats without times: utkinect (time = frame / rate, default 30)
  /// and msr-action3d (time = row / rate, default 15); 0 takes the default.
  double rate = 0;
};

/// Reads a recording into the skeleton CSV contract: 20 Kinect v1 joints in metres, Kinect v1
/// camera space, times strictly increasing, states where the format has a confidence (all but
/// utkinect). UTKinect: of lines with a repeated frame number the first is kept.
/// @throws FormatError for an unknown `from`, a joint map given for utkinect or msr-action3d or
/// written for another tracker, a joint map entry naming no joint of the tracker ("<map>: line L,
/// column C: joints.Spine: no Kinect v2 joint 'Spine2'"), and every reader's errors.
SkeletonSequence read_kinect_recording(const std::string& path,
                                       const KinectRecordingOptions& options);

}  // namespace morphkit
