// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The calibration-skeleton JSON (docs/formats.md, "type": "calibration_skeleton"): the 2D
/// joints of a calibration silhouette, and optionally the 3D posture they were seen in, from
/// which pose-deform fits its camera.
#include <cstddef>
#include <istream>
#include <ostream>
#include <string>

#include "core/deform/joint_camera.h"
#include "core/posture/skeleton.h"

namespace morphkit {

struct CalibrationSkeleton {
  Joints2 joints = Joints2::Zero();     ///< the 20 joints in the silhouette's pixel frame (y down)
  bool has_posture = false;             ///< whether `posture` was given
  Skeleton posture = Skeleton::Zero();  ///< the calibration posture, metres, Kinect camera space
  int image_width = 0, image_height = 0;  ///< the silhouette's size in pixels; 0: unknown
};

/// Writes the JSON: joints (and posture) as objects keyed by joint name in Kinect SDK order,
/// numbers in shortest round-trip form. @throws InvalidInput for a non-finite coordinate.
void write_calibration_skeleton_json(std::ostream& out, const CalibrationSkeleton& skeleton);

/// Size limit of a calibration-skeleton file (docs/robustness.md).
constexpr std::size_t kMaxCalibrationSkeletonJsonBytes = std::size_t{1} << 20;

/// Reads the JSON. Every one of the 20 joints must be given (unknown joint names are refused).
/// @param name  file name used in error messages.
/// @throws FormatError with the JSON path of the first problem ("joints.HandLeft: missing").
CalibrationSkeleton read_calibration_skeleton_json(std::istream& in, const std::string& name);

}  // namespace morphkit
