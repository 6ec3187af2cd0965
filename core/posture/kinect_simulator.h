// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdint>
#include <vector>

#include "core/posture/skeleton.h"

namespace morphkit {

/// jitter and bone_drift default to what posture-sim --calibrate measured on the six
/// UTKinect-Action3D files (4195 frames): 0.0018 m and 0.125 (docs/man/posture-sim.md).
struct KinectSimulatorOptions {
  double jitter = 0.0018;        ///< per-coordinate Gaussian noise std, metres
  double bone_drift = 0.125;     ///< relative bone-length variation (std of a slow sinusoid)
  double surface_bias = 0.03;    ///< joints pulled toward the camera (body surface), metres
  double occlusion_bias = 0.08;  ///< occluded joints snap this far in front of the torso, metres
  /// Per-coordinate std (metres) of the frame-to-frame error of an inferred joint: the SDK
  /// guesses where it cannot see, and the guess jumps (occluded joints and, facing away, the
  /// swapped limbs). 0 gives an inferred joint the tracked jitter times 3 (the old model).
  double inferred_jitter = 0.03;
  bool left_right_confusion = true;  ///< swap left and right when the subject faces away
  /// Facing away, the swapped (left/right) joints are reported as inferred, not tracked: the
  /// body-part classifier has no confident labels for a back view (thesis 7.1, Fig. 7.1:
  /// turning around leaves few valid joints, with low reliability).
  bool confusion_inferred = true;
  double rate = 30;  ///< frames per second, for the drift frequencies
  std::uint64_t seed = 1;
};

struct KinectSimulation {
  std::vector<Skeleton> skeletons;  ///< simulated Kinect frames, camera space, metres
  std::vector<JointStates> states;  ///< 2 tracked, 1 inferred (occluded)
  int occluded = 0;                 ///< joint-frames marked inferred
  int confused = 0;                 ///< frames with left and right swapped
};

/// Turns ground-truth skeletons (camera space, metres) into plausible Kinect v1 skeletons:
/// bone-length drift, surface bias toward the camera, occlusion behind the torso (inferred,
/// biased and jumpy), left/right confusion when facing away (the swapped joints inferred), and
/// jitter. As on a real Kinect v1, the large, jumpy errors and bone-length violations are on the
/// joints it reports as inferred; tracked joints keep the calibrated drift, bias and jitter.
/// Deterministic for a seed.
KinectSimulation simulate_kinect(const std::vector<Skeleton>& mocap,
                                 const KinectSimulatorOptions& options = {});

}  // namespace morphkit
