// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdint>

#include "core/posture/kinect_simulator.h"

namespace morphkit {

/// The ranges random_kinect_errors() draws a Kinect error model from (uniform in each interval;
/// the defaults of KinectSimulatorOptions lie inside them). Documented in docs/man/posture-sim.md.
struct KinectErrorRanges {
  double jitter[2] = {0.001, 0.004};            ///< per-coordinate noise std, metres
  double bone_drift[2] = {0.05, 0.2};           ///< relative bone-length variation
  double surface_bias[2] = {0.0, 0.06};         ///< pull toward the camera, metres
  double occlusion_bias[2] = {0.03, 0.15};      ///< occluded joints in front of the torso, metres
  double inferred_jitter[2] = {0.01, 0.06};     ///< error std of an inferred joint, metres
  double confusion_probability = 0.8;           ///< left/right swap when facing away
  double confusion_inferred_probability = 0.5;  ///< the swapped joints reported as inferred
};

/// A Kinect error model drawn from `ranges` (a different sensor, room and subject for every
/// seed); `seed` also becomes the returned options' noise seed. Deterministic for a seed.
/// @throws InvalidInput if a range is empty, reversed or outside what simulate_kinect() accepts.
KinectSimulatorOptions random_kinect_errors(std::uint64_t seed,
                                            const KinectErrorRanges& ranges = {});

}  // namespace morphkit
