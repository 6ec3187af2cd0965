// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// posture-sim's command line (docs/man/posture-sim.md).
#include <string>

#include <CLI/CLI.hpp>

#include "core/posture/kinect_simulator.h"
#include "core/posture/procedural_motion.h"
#include "core/posture/scale_body.h"

namespace morphkit::tools::posture_sim {

struct Args {
  ProceduralMotionOptions motion;  ///< --motion, --seconds, --height (defaults there)
  KinectSimulatorOptions kinect;   ///< --jitter, --bone-drift, --surface-bias, --no-confusion,
                                   ///< --inferred-jitter, --confusion-tracked
  int seed = 1;                    ///< --seed, for the motion and the simulated noise
  bool random_errors = false;      ///< --random-errors: draw the error model from --seed
  BodyScale body;                  ///< --body-scale, --arm-scale, --leg-scale
  std::string kinect_out;          ///< -k: simulated Kinect CSV
  std::string mocap_out;           ///< -m: ground-truth mocap CSV
  std::string calibrate;           ///< --calibrate DIR: print noise figures of joints_*.txt
  std::string bvh;                 ///< --bvh FILE: mocap from BVH instead of --motion
  std::string joint_map;           ///< --joint-map FILE: BVH joint map JSON; "" uses the built-in
  std::string clip;                ///< --clip FILE: .bvh, .amc or .v3d mocap instead of --motion
  std::string asf;                 ///< --asf FILE: the ASF skeleton of an .amc --clip
  double clip_rate = 0;            ///< --clip-rate HZ: .amc/.v3d frames per second (0: default)
  std::string silhouette;          ///< --silhouette FILE.png: capsule figure of mocap frame --frame
  std::string skeleton_out;        ///< --calibration-skeleton FILE.json: its joints and posture
  int frame = 0;                   ///< --frame: the mocap row (0-based) drawn by --silhouette
  std::string image_size = "256x256";  ///< --image-size WxH of --silhouette
  int verbosity = 0;
};

/// Adds the options of the command line to `app`, bound to the fields of `a`; the final
/// callback checks the combinations and throws CLI::ValidationError (exit code 2).
void add_args(CLI::App& app, Args& a);

}  // namespace morphkit::tools::posture_sim
