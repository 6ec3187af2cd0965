// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/posture-sim/args.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "tools/tool_test_argv.h"

namespace {

using morphkit::tools::posture_sim::add_args;
using morphkit::tools::posture_sim::Args;

const std::string kClip = MORPHKIT_TESTDATA_DIR "/posture/clips/tiny.amc";
const std::string kAsf = MORPHKIT_TESTDATA_DIR "/posture/clips/tiny.asf";

Args parse(std::vector<std::string> args) {
  return morphkit::test::parse_tool_args<Args>("posture-sim", std::move(args), add_args);
}

// "" when `posture-sim args...` is a usage error (exit 2, one stderr line) that says `says`.
std::string usage(std::vector<std::string> args, const std::string& says) {
  using namespace morphkit::test;
  return usage_error_problem(run_tool_args<Args>("posture-sim", std::move(args), add_args),
                             "posture-sim", says);
}

}  // namespace

TEST_CASE("posture-sim args: defaults match the library defaults") {
  const Args a = parse({"-k", "k.csv", "-m", "m.csv"});
  const morphkit::ProceduralMotionOptions motion;
  const morphkit::KinectSimulatorOptions kinect;
  CHECK(a.motion.kind == motion.kind);
  CHECK(a.motion.seconds == motion.seconds);
  CHECK(a.motion.height == motion.height);
  CHECK(a.kinect.jitter == kinect.jitter);
  CHECK(a.kinect.bone_drift == kinect.bone_drift);
  CHECK(a.kinect.left_right_confusion == kinect.left_right_confusion);
  CHECK(a.kinect_out == "k.csv");
  CHECK(a.mocap_out == "m.csv");
  CHECK(a.image_size == "256x256");
}

TEST_CASE("posture-sim args: one --seed seeds the motion and, independently, the noise") {
  const Args a = parse({"-k", "k.csv", "-m", "m.csv", "--seed", "7", "--motion", "wave",
                        "--no-confusion", "--clip", kClip, "--asf", kAsf, "--clip-rate", "60"});
  CHECK(a.motion.seed == 7);
  CHECK(a.kinect.seed == 7 + 1000003);
  CHECK(a.motion.kind == "wave");
  CHECK_FALSE(a.kinect.left_right_confusion);
  CHECK(a.clip == kClip);
  CHECK(a.asf == kAsf);
  CHECK(a.clip_rate == 60);
}

TEST_CASE("posture-sim args: usage errors exit 2 with one line naming the option") {
  CHECK(usage({"--motion", "walk"}, "-k, -m: both are required") == "");
  CHECK(usage({"--motion", "dance", "-k", "k.csv", "-m", "m.csv"}, "--motion") == "");
  CHECK(usage({"--silhouette", "s.png", "--image-size", "8x8"}, "expected WxH, 16..8192") == "");
  CHECK(usage({"-k", "k.csv", "-m", "m.csv", "--calibration-skeleton", "c.json"},
              "--calibration-skeleton: needs --silhouette") == "");
  CHECK(usage({"-k", "k.csv", "-m", "m.csv", "--asf", kAsf}, "--asf") == "");
  CHECK(usage({"-k", "-", "-m", "-"}, "-k, -m, --silhouette, --calibration-skeleton: at most") ==
        "");
  CHECK(usage({"-k", "k.csv", "-m", "m.csv", "--clip", "-", "--asf", "-"}, "(stdin)") == "");
  CHECK(usage({"-k", "k.csv", "-m", "m.csv", "--body-scale", "3"}, "--body-scale") == "");
}
