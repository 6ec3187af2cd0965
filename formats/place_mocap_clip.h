// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The placement and resampling every mocap reader shares (docs/formats.md, "Mocap clips").
#include <vector>

#include <Eigen/Core>

#include "formats/skeleton_csv.h"

namespace morphkit {

/// Where and how often a mocap clip is put in Kinect camera space.
struct MocapPlacement {
  double rate = 30;       ///< output frames per second (Kinect v1); positions linearly resampled
  double distance = 3.0;  ///< metres from the camera of the first-frame root
  double floor_y = -1.0;  ///< floor height in camera space, metres: the lowest first-frame joint
};

/// Resamples a clip to `placement.rate` and places it in Kinect camera space: turned about the
/// vertical so that `forward` faces the camera (-z), its first-frame root (HipCenter) moved to
/// x = 0, z = distance, and its lowest first-frame joint onto y = floor_y.
/// @param raw  the clip's frames, 20 Kinect joints each, metres, y up, right-handed; not empty
/// @param frame_time  seconds between raw frames, > 0
/// @param forward  the subject's forward direction in raw coordinates (its y is ignored), or zero
///   to take it from the first frame: the horizontal normal of the left-to-right axis of the
///   hips plus the shoulders (left minus right, crossed with +y)
/// @return frames 0, 1, ... at times i / rate up to the clip's duration; no states
/// @throws InvalidInput if raw is empty, frame_time or placement.rate is not positive, or the
///   forward direction is vertical or zero
SkeletonSequence place_mocap_clip(const std::vector<Skeleton>& raw, double frame_time,
                                  const Eigen::Vector3d& forward, const MocapPlacement& placement);

}  // namespace morphkit
