// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/posture/skeleton.h"

namespace morphkit {

struct KinectNoiseFigures {
  int sequences = 0;
  int frames = 0;
  double jitter = 0;      ///< per-coordinate noise std estimate, metres
  double bone_drift = 0;  ///< median over bones of the per-sequence coefficient of variation
};

/// Noise figures of real Kinect sequences, to calibrate KinectSimulatorOptions. Jitter: for white
/// noise of std sigma, the second difference x[t+1] - 2 x[t] + x[t-1] has std sqrt(6) sigma; its
/// median absolute value (robust to fast motion) times 1.4826 / sqrt(6) estimates sigma, median
/// over joints and axes. Bone drift: std / mean of each bone's length within a sequence, averaged
/// over sequences, median over bones.
/// @throws InvalidInput if no sequence has at least 3 frames.
KinectNoiseFigures kinect_noise_figures(const std::vector<std::vector<Skeleton>>& sequences);

}  // namespace morphkit
