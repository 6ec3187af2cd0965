// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/arap-interp/args.h"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "tools/tool_test_argv.h"

namespace {

using morphkit::tools::arap_interp::add_args;
using morphkit::tools::arap_interp::Args;
using morphkit::tools::arap_interp::Ease;
using morphkit::tools::arap_interp::frame_times;
using morphkit::tools::arap_interp::interpolation_method_name;
using morphkit::tools::arap_interp::rotation_method_name;

const std::string kMesh = MORPHKIT_TESTDATA_DIR "/arap-interp/square_fan.json";

Args parse(std::vector<std::string> args) {
  return morphkit::test::parse_tool_args<Args>("arap-interp", std::move(args), add_args);
}

// "" when `arap-interp args...` is a usage error (exit 2, one stderr line) that says `says`.
std::string usage(std::vector<std::string> args, const std::string& says) {
  using namespace morphkit::test;
  return usage_error_problem(run_tool_args<Args>("arap-interp", std::move(args), add_args),
                             "arap-interp", says);
}

}  // namespace

TEST_CASE("arap-interp args: defaults match the library defaults") {
  const Args a = parse({kMesh});
  const morphkit::ArapOptions library;
  CHECK(a.frames == 11);
  CHECK(a.times.empty());
  CHECK(a.arap.method == library.method);
  CHECK(a.arap.rotation.method == library.rotation.method);
  CHECK(a.arap.rotation.start_triangle == library.rotation.start_triangle);
  CHECK(a.arap.rotation.thin_angle_deg == library.rotation.thin_angle_deg);
  CHECK_FALSE(a.arap.rotation.turn_deg.has_value());
  CHECK(a.arap.anchor == library.anchor);
  CHECK(a.ease == Ease::linear);
  CHECK(a.mesh == kMesh);
  CHECK(a.output == "-");
}

TEST_CASE("arap-interp args: options bind to the library options") {
  const Args a = parse({kMesh, "--times", "0,0.5,1", "--method", "linear", "--rotation",
                        "propagate", "--start-triangle", "2", "--turn", "-200", "--anchor", "3",
                        "--ease", "smoothstep", "--thin-angle", "10"});
  CHECK(a.times == std::vector<double>{0, 0.5, 1});
  CHECK(a.arap.method == morphkit::InterpolationMethod::linear);
  CHECK(a.arap.rotation.method == morphkit::RotationMethod::propagate);
  CHECK(a.arap.rotation.start_triangle == 2);
  REQUIRE(a.arap.rotation.turn_deg.has_value());
  CHECK(*a.arap.rotation.turn_deg == -200);
  CHECK(a.arap.anchor == 3);
  CHECK(a.ease == Ease::smoothstep);
  CHECK(a.arap.rotation.thin_angle_deg == 10);
}

TEST_CASE("arap-interp args: usage errors") {
  CHECK_THROWS_AS(parse({kMesh, "--rotation", "spin"}), CLI::ParseError);
  CHECK_THROWS_AS(parse({kMesh, "--frames", "3", "--times", "0,1"}), CLI::ParseError);
  CHECK_THROWS_AS(parse({kMesh, "--anchor", "middle"}), CLI::ParseError);
  CHECK_THROWS_AS(parse({kMesh, "--frames", "1"}), CLI::ParseError);
  CHECK_THROWS_AS(parse({kMesh, "--report", "-", "--gltf", "-"}), CLI::ParseError);
}

TEST_CASE("arap-interp args: usage errors exit 2 with one line naming the option") {
  CHECK(usage({kMesh, "--rotation", "spin"}, "--rotation") == "");
  CHECK(usage({kMesh, "--frames", "1"}, "--frames") == "");
  CHECK(usage({kMesh, "--frames", "3", "--times", "0,1"}, "--times") == "");
  CHECK(usage({kMesh, "--report", "-", "--gltf", "-"}, "at most one of them can be - (stdout)") ==
        "");
  CHECK(morphkit::test::run_tool_args<Args>("arap-interp", {kMesh}, add_args).code ==
        morphkit::test::kParsed);
}

// Regression: --times 1.5 was refused after parsing, with exit code 3, while --frames 1 exits 2.
TEST_CASE("arap-interp args: a time outside [0, 1] is a usage error, exit 2") {
  for (const char* times : {"0,1.5", "-0.25", "nan", "0,inf", "0,x", "0.5x"}) {
    INFO(times);
    CHECK(usage({kMesh, "--times", times}, "--times") == "");
  }
  CHECK(parse({kMesh, "--times", "0,1e-3,1"}).times == std::vector<double>{0, 1e-3, 1});
}

TEST_CASE("arap-interp args: frame times, evenly spaced or eased") {
  CHECK(frame_times(parse({kMesh, "--frames", "5"})) == std::vector<double>{0, 0.25, 0.5, 0.75, 1});
  CHECK(frame_times(parse({kMesh, "--times", "1,0"})) == std::vector<double>{1, 0});
  const std::vector<double> eased =
      frame_times(parse({kMesh, "--frames", "3", "--ease", "smoothstep"}));
  CHECK(eased == std::vector<double>{0, 0.5, 1});  // 3 t^2 - 2 t^3 fixes 0, 1/2 and 1
  const std::vector<double> quarter =
      frame_times(parse({kMesh, "--times", "0.25", "--ease", "smoothstep"}));
  CHECK(quarter == std::vector<double>{0.25 * 0.25 * (3 - 2 * 0.25)});
}

TEST_CASE("arap-interp args: the report names each method as the command line spells it") {
  for (const std::string name : {"naive", "propagate", "bfs"}) {
    CHECK(rotation_method_name(parse({kMesh, "--rotation", name}).arap.rotation.method) == name);
  }
  for (const std::string name : {"arap", "linear"}) {
    CHECK(interpolation_method_name(parse({kMesh, "--method", name}).arap.method) == name);
  }
}

TEST_CASE("arap-interp args: textures and frames of the mesh files") {
  const std::string texture = MORPHKIT_TESTDATA_DIR "/silhouettes/human_texture.png";
  const Args plain = parse({kMesh});
  CHECK(plain.source_image.empty());
  CHECK(plain.image_frame.empty());
  CHECK_FALSE(plain.pixel_frame);
  const Args a = parse({kMesh, "--gltf", "m.glb", "--source-image", texture, "--target-image",
                        texture, "--image-frame", "64x32", "--pixel-frame"});
  CHECK(a.source_image == texture);
  CHECK(a.target_image == texture);
  CHECK(a.image_frame == "64x32");
  CHECK(a.pixel_frame);
  CHECK(usage({kMesh, "--source-image", texture}, "needs --gltf or --obj-sequence") == "");
  CHECK(usage({kMesh, "--gltf", "m.glb", "--image-frame", "64"}, "--image-frame") == "");
}

TEST_CASE("arap-interp args: keyframe options, their defaults and their counts") {
  using morphkit::KeyframeInterpolation;
  using morphkit::tools::arap_interp::keyframe_options;
  const Args plain = parse({kMesh});
  const morphkit::KeyframeOptions library;
  CHECK(plain.interpolation == library.interpolation);
  CHECK(plain.loop == library.loop);
  CHECK(keyframe_options(plain, 3).times.empty());
  const Args a = parse({kMesh, "--keyframe-times", "0,0.25,0.5,1", "--loop", "--interpolation",
                        "piecewise", "--turn", "0,90,180"});
  CHECK(a.interpolation == KeyframeInterpolation::piecewise);
  const morphkit::KeyframeOptions o = keyframe_options(a, 3);
  CHECK(o.loop);
  CHECK(o.times == std::vector<double>{0, 0.25, 0.5, 1});
  CHECK(o.turns_deg == std::vector<double>{0, 90, 180});
  CHECK_FALSE(o.arap.rotation.turn_deg.has_value());
  CHECK_THROWS_AS(keyframe_options(a, 4), CLI::ValidationError);  // 4 times for 5 keyframes
  CHECK(usage({kMesh, "--keyframe-times", "0,0.5,0.5"}, "strictly increasing") == "");
  CHECK(usage({kMesh, "--keyframe-times", "0,2"}, "not a time in [0, 1]") == "");
  CHECK(usage({kMesh, "--interpolation", "cubic"}, "--interpolation") == "");
}
