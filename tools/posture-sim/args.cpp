// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/posture-sim/args.h"

#include <cstdint>
#include <cstdio>

#include "core/posture/random_kinect_errors.h"

#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/require_one_dash.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::posture_sim {

void add_args(CLI::App& app, Args& a) {
  app.add_option("--motion", a.motion.kind, "Procedural motion")
      ->check(CLI::IsMember({"walk", "wave", "turn", "calibrate", "reach", "hide", "cross"}))
      ->capture_default_str();
  app.add_option("--seconds", a.motion.seconds, "Duration")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  app.add_option("--height", a.motion.height, "Subject height, metres")
      ->check(CLI::Range(0.5, 2.5))
      ->capture_default_str();
  app.add_option("--seed", a.seed, "Seed of the motion variation and the noise")
      ->check(CLI::Range(0, 2147483647))
      ->capture_default_str();
  app.add_option("--jitter", a.kinect.jitter, "Per-coordinate noise std, metres")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--bone-drift", a.kinect.bone_drift, "Relative bone-length variation")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  app.add_option("--surface-bias", a.kinect.surface_bias, "Bias toward the camera, metres")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_flag("--no-confusion{false}", a.kinect.left_right_confusion,
               "No left/right swap when facing away");
  app.add_option("--inferred-jitter", a.kinect.inferred_jitter,
                 "Per-coordinate error std of an inferred joint, metres (0: 3 x jitter)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_flag("--confusion-tracked{false}", a.kinect.confusion_inferred,
               "Facing away, keep the swapped joints tracked (not inferred)");
  app.add_flag("--random-errors", a.random_errors,
               "Draw the Kinect error model from the documented ranges with --seed (replaces the "
               "error options)");
  app.add_option("--body-scale", a.body.overall, "Scale every bone of the mocap body")
      ->check(CLI::Range(0.5, 2.0))
      ->capture_default_str();
  app.add_option("--arm-scale", a.body.arms, "Scale the arm bones further (limb ratios)")
      ->check(CLI::Range(0.5, 2.0))
      ->capture_default_str();
  app.add_option("--leg-scale", a.body.legs, "Scale the leg bones further (limb ratios)")
      ->check(CLI::Range(0.5, 2.0))
      ->capture_default_str();
  app.add_option("-k,--kinect", a.kinect_out, "Simulated Kinect skeleton CSV to write")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("-m,--mocap", a.mocap_out, "Ground-truth mocap skeleton CSV to write")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("--bvh", a.bvh,
                 "Mocap from a BVH file (Bandai-Namco or CMU skeleton) instead of --motion")
      ->type_name("FILE")
      ->check(input_file());
  app.add_option("--joint-map", a.joint_map, "BVH joint map JSON for other skeletons")
      ->type_name("FILE")
      ->check(input_file());
  auto* clip = app.add_option("--clip", a.clip,
                              "Mocap from a clip instead of --motion: .bvh, .amc (ASF/AMC) or .v3d")
                   ->type_name("FILE")
                   ->check(input_file())
                   ->excludes("--bvh");
  app.add_option("--asf", a.asf, "The ASF skeleton of an .amc --clip (default: the .asf beside it)")
      ->type_name("FILE")
      ->check(input_file())
      ->needs(clip);
  app.add_option("--clip-rate", a.clip_rate,
                 "Frames per second of an .amc or .v3d --clip (0: 120 for AMC, 179 for V3D)")
      ->check(CLI::Range(0.0, 100000.0))
      ->needs(clip)
      ->capture_default_str();
  app.add_option("--calibrate", a.calibrate,
                 "Print jitter and bone-length variation of the UTKinect files joints_*.txt in DIR")
      ->type_name("DIR");
  app.add_option("--silhouette", a.silhouette,
                 "Draw mocap row --frame as a capsule silhouette (white on black PNG)")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("--calibration-skeleton", a.skeleton_out,
                 "With --silhouette: write the figure's 2D joints and 3D posture (JSON)")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("--frame", a.frame, "Mocap row (0-based) for --silhouette")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--image-size", a.image_size, "Silhouette size WxH in pixels")
      ->check([](const std::string& s) {
        int w = 0, h = 0;
        char x = 0, rest = 0;
        return std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &rest) == 3 && x == 'x' && w >= 16 &&
                       h >= 16 && w <= 8192 && h <= 8192
                   ? std::string()
                   : std::string("expected WxH, 16..8192 each");
      })
      ->capture_default_str();
  add_verbosity_flag(app, a.verbosity);
  app.callback([&a] {
    if (!a.skeleton_out.empty() && a.silhouette.empty()) {
      throw CLI::ValidationError("--calibration-skeleton", "needs --silhouette");
    }
    if (a.calibrate.empty() && a.silhouette.empty() &&
        (a.kinect_out.empty() || a.mocap_out.empty())) {
      throw CLI::ValidationError("-k, -m",
                                 "both are required unless --calibrate or --silhouette is given");
    }
    require_one_dash(Dash::stdin_input, "--bvh, --clip, --joint-map, --asf",
                     {a.bvh, a.clip, a.joint_map, a.asf});
    require_one_dash(Dash::stdout_output, "-k, -m, --silhouette, --calibration-skeleton",
                     {a.kinect_out, a.mocap_out, a.silhouette, a.skeleton_out});
    a.motion.seed = a.kinect.seed = static_cast<std::uint64_t>(a.seed);
    a.kinect.seed += 1000003;  // independent of the motion's draws
    if (a.random_errors) a.kinect = random_kinect_errors(a.kinect.seed);
  });
}

}  // namespace morphkit::tools::posture_sim
