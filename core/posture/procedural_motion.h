// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/posture/skeleton.h"

namespace morphkit {

struct ProceduralMotionOptions {
  std::string kind = "walk";  ///< "walk" (toward the camera), "wave" (right hand), "turn" (a walk
                              ///< in a circle, facing away half of the time), "calibrate"
                              ///< (standing, arms and legs held away from the body: a calibration
                              ///< pose), "reach" (calibrate, but the right hand moves in front of
                              ///< the belly and back every 4 s: self-occlusion, thesis ch. 6),
                              ///< "hide" (the left hand behind the back), "cross" (both forearms
                              ///< across the belly, the right one nearer the camera)
  double seconds = 10;        ///< duration
  double rate = 30;           ///< frames per second (Kinect v1)
  double height = 1.75;       ///< subject height in metres; bone lengths scale with it
  std::uint64_t seed = 1;     ///< varies step length, frequencies and phases
};

/// Ground-truth ("mocap") skeletons of a simple procedural motion, in Kinect camera space
/// (metres, y up, the subject 2-3.5 m in front of the camera at z > 0, feet near y = -1).
/// Test and simulation data only: nothing but the simulator depends on how it moves.
/// @throws InvalidInput for an unknown kind or a non-positive duration, rate or height.
std::vector<Skeleton> procedural_motion(const ProceduralMotionOptions& options);

}  // namespace morphkit
