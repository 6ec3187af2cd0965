// SPDX-License-Identifier: GPL-3.0-or-later
// posture-sim: paired Kinect/mocap skeleton CSVs from procedural motions, and noise figures of
// real Kinect recordings (docs/man/posture-sim.md).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "core/deform/capsule_silhouette.h"
#include "core/deform/frame_posture.h"
#include "core/errors.h"
#include "core/posture/kinect_noise_figures.h"
#include "core/posture/kinect_simulator.h"
#include "core/posture/procedural_motion.h"
#include "formats/bvh.h"
#include "formats/format_error.h"
#include "formats/format_number.h"
#include "formats/json_calibration_skeleton.h"
#include "formats/json_joint_map.h"
#include "formats/mocap_clip.h"
#include "formats/png_image.h"
#include "formats/skeleton_csv.h"
#include "formats/utkinect_skeletons.h"
#include "formats/write_file_atomically.h"
#include "tools/common/log.h"
#include "tools/common/run_tool.h"
#include "tools/posture-sim/args.h"

namespace morphkit::tools::posture_sim {
namespace {

constexpr const char* kTool = "posture-sim";

int calibrate(const Args& a, const Log& log) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(a.calibrate, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("joints_", 0) == 0 && e.path().extension() == ".txt")
      files.push_back(e.path().string());
  }
  if (ec || files.empty()) throw FormatError(a.calibrate, "no UTKinect joints_*.txt files found");
  std::sort(files.begin(), files.end());
  std::vector<std::vector<Skeleton>> sequences;
  for (const std::string& f : files) {
    sequences.push_back(read_utkinect_skeletons(f).skeletons);
    log.info("read " + std::to_string(sequences.back().size()) + " frames from " + f);
  }
  const KinectNoiseFigures n = kinect_noise_figures(sequences);
  std::cout << "sequences " << n.sequences << "\nframes " << n.frames << "\njitter_m "
            << format_number(n.jitter) << "\nbone_drift " << format_number(n.bone_drift) << "\n";
  return 0;
}

// The capsule figure of one mocap frame, framed by an orthographic camera (core/deform).
void silhouette(const Args& a, const std::vector<Skeleton>& mocap, const Log& log) {
  if (a.frame >= static_cast<int>(mocap.size())) {
    throw InvalidInput("--frame " + std::to_string(a.frame) + ": the motion has only " +
                       std::to_string(mocap.size()) + " frames");
  }
  int w = 0, h = 0;
  std::sscanf(a.image_size.c_str(), "%dx%d", &w, &h);
  const Skeleton& posture = mocap[static_cast<std::size_t>(a.frame)];
  const JointCamera camera = frame_posture(posture, w, h);
  const SilhouetteMask mask =
      render_capsule_silhouette(camera.project(posture), w, h, capsule_figure(camera));
  RgbaImage image(w, h);
  for (int i = 0; i < w * h; ++i) {
    const std::uint8_t v = mask.pixels[static_cast<std::size_t>(i)];
    image.set(i % w, i / w, Rgba8{v, v, v, 255});
  }
  write_png(a.silhouette, image);
  if (!a.skeleton_out.empty()) {
    const CalibrationSkeleton s{camera.project(posture), true, posture, w, h};
    write_file_atomically(a.skeleton_out,
                          [&](std::ostream& o) { write_calibration_skeleton_json(o, s); });
  }
  log.info("drew frame " + std::to_string(a.frame) + " at " + std::to_string(camera.scale) +
           " pixels per metre");
}

SkeletonSequence sequence(std::vector<Skeleton> skeletons, double rate) {
  SkeletonSequence s;
  for (std::size_t i = 0; i < skeletons.size(); ++i) {
    s.frames.push_back(static_cast<long long>(i));
    s.times.push_back(i / rate);
  }
  s.skeletons = std::move(skeletons);
  return s;
}

int run(const Args& a) {
  const Log log(kTool, a.verbosity);
  if (!a.calibrate.empty()) return calibrate(a, log);
  MocapClipOptions bvh;
  if (!a.joint_map.empty()) read_joint_map_json(a.joint_map, bvh);
  bvh.asf = a.asf;
  bvh.source_rate = a.clip_rate;
  std::vector<Skeleton> mocap = !a.bvh.empty()    ? read_bvh_skeletons(a.bvh, bvh).skeletons
                                : !a.clip.empty() ? read_mocap_clip(a.clip, bvh).skeletons
                                                  : procedural_motion(a.motion);
  mocap = scale_body(mocap, a.body);
  KinectSimulatorOptions options = a.kinect;
  options.rate = a.motion.rate;
  if (a.random_errors) {
    log.info("error model: jitter " + format_number(options.jitter) + " m, bone drift " +
             format_number(options.bone_drift) + ", surface bias " +
             format_number(options.surface_bias) + " m, occlusion bias " +
             format_number(options.occlusion_bias) + " m, inferred jitter " +
             format_number(options.inferred_jitter) + " m, confusion " +
             (options.left_right_confusion ? (options.confusion_inferred ? "inferred" : "tracked")
                                           : "off"));
  }
  const KinectSimulation sim = simulate_kinect(mocap, options);
  log.info(std::to_string(mocap.size()) + " frames of '" +
           (a.bvh.empty() ? (a.clip.empty() ? a.motion.kind : a.clip) : a.bvh) + "'; " +
           std::to_string(sim.occluded) + " joint-frames inferred, " +
           std::to_string(sim.confused) + " frames with left and right swapped");
  if (!a.silhouette.empty()) silhouette(a, mocap, log);
  if (a.kinect_out.empty() && a.mocap_out.empty()) return 0;
  SkeletonSequence k = sequence(sim.skeletons, a.motion.rate);
  k.states = sim.states;
  const SkeletonSequence m = sequence(std::move(mocap), a.motion.rate);
  write_file_atomically(a.mocap_out, [&](std::ostream& o) { write_skeleton_csv(o, m); });
  write_file_atomically(a.kinect_out, [&](std::ostream& o) { write_skeleton_csv(o, k); });
  return 0;
}

}  // namespace
}  // namespace morphkit::tools::posture_sim

int main(int argc, char** argv) {
  using namespace morphkit::tools::posture_sim;
  Args args;
  return morphkit::tools::run_tool(
      kTool, "Simulate paired Kinect/mocap skeleton CSVs, or measure real Kinect noise", argc, argv,
      [&](CLI::App& app) { add_args(app, args); }, [&] { return run(args); });
}
