// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/pose-deform/args.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "tools/tool_test_argv.h"

namespace {

using morphkit::tools::pose_deform::add_args;
using morphkit::tools::pose_deform::Args;

const std::string kDir = MORPHKIT_TESTDATA_DIR "/pose-deform/";
const std::string kMesh = kDir + "mesh.json", kSkeleton = kDir + "calibration.json",
                  kPosture = kDir + "reach.csv";

Args parse(std::vector<std::string> args) {
  return morphkit::test::parse_tool_args<Args>("pose-deform", std::move(args), add_args);
}

// "" when `pose-deform args...` is a usage error (exit 2, one stderr line) that says `says`.
std::string usage(std::vector<std::string> args, const std::string& says) {
  using namespace morphkit::test;
  return usage_error_problem(run_tool_args<Args>("pose-deform", std::move(args), add_args),
                             "pose-deform", says);
}

}  // namespace

TEST_CASE("pose-deform args: defaults match the library defaults") {
  const Args a = parse({kMesh, "--skeleton", kSkeleton});
  const morphkit::PoseDeformOptions library;
  CHECK(a.mesh == kMesh);
  CHECK(a.skeleton == kSkeleton);
  CHECK(a.posture == "-");
  CHECK(a.frame == -1);
  CHECK(a.camera == "orthographic");
  CHECK(a.focal == 0);
  CHECK(a.scale == 0);
  CHECK(a.offset.empty());
  CHECK(a.output == "-");
  CHECK(a.deform.blend_width == library.blend_width);
  CHECK(a.deform.arap_iterations == library.arap_iterations);
}

TEST_CASE("pose-deform args: every option binds to its field") {
  const Args a = parse({kMesh, "--skeleton", kSkeleton, "--posture", kPosture, "--frame", "60",
                        "--camera", "pinhole", "--focal", "500", "--blend-width", "0.2",
                        "--arap-iterations", "4", "-o", "posed.json", "--report", "r.json"});
  CHECK(a.posture == kPosture);
  CHECK(a.frame == 60);
  CHECK(a.camera == "pinhole");
  CHECK(a.focal == 500);
  CHECK(a.deform.blend_width == 0.2);
  CHECK(a.deform.arap_iterations == 4);
  CHECK(a.output == "posed.json");
  CHECK(a.report == "r.json");
  const Args b = parse({kMesh, "--skeleton", kSkeleton, "--scale", "120", "--offset", "3,4"});
  CHECK(b.scale == 120);
  CHECK(b.offset == std::vector<double>{3, 4});
}

// Regression: a missing --skeleton was found only after reading the mesh, with exit code 3.
TEST_CASE("pose-deform args: --skeleton is required, a usage error (exit 2)") {
  CHECK(usage({kMesh, "--posture", kPosture}, "--skeleton") == "");
}

// Regression: --skeleton - passed the parser and was then opened as a file named "-".
TEST_CASE("pose-deform args: --skeleton - reads stdin unless another input does") {
  CHECK(parse({kMesh, "--skeleton", "-", "--posture", kPosture}).skeleton == "-");
  // --posture is stdin by default.
  CHECK(usage({kMesh, "--skeleton", "-"},
              "MESH, --skeleton, --posture: at most one of them can be - (stdin)") == "");
  CHECK(usage({"-", "--skeleton", "-", "--posture", kPosture}, "(stdin)") == "");
  CHECK(usage({"-", "--skeleton", kSkeleton}, "(stdin)") == "");
}

TEST_CASE("pose-deform args: usage errors exit 2 with one line naming the option") {
  const std::vector<std::string> ok = {kMesh, "--skeleton", kSkeleton, "--posture", kPosture};
  const auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> args = ok;
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  CHECK(usage(with({"--scale", "100"}), "--scale, --offset: give both or neither") == "");
  CHECK(usage(with({"--offset", "1,2"}), "give both or neither") == "");
  CHECK(usage(with({"--focal", "500"}), "--focal: needs --camera pinhole") == "");
  CHECK(usage(with({"--camera", "pinhole", "--focal", "500", "--scale", "9", "--offset", "1,2"}),
              "conflicts with --scale") == "");
  CHECK(usage(with({"--camera", "fisheye"}), "--camera") == "");
  CHECK(usage(with({"--blend-width", "0.6"}), "--blend-width") == "");
  CHECK(usage({"--skeleton", kSkeleton}, "MESH") == "");
}
