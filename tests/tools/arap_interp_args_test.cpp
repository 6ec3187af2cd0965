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

const std::string kMesh = MORPHKIT_TESTDATA_DIR "/arap-interp/square_fan.json";

Args parse(std::vector<std::string> args) {
  return morphkit::test::parse_tool_args<Args>("arap-interp", std::move(args), add_args);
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
