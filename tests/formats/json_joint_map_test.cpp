// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_joint_map.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "formats/format_test_support.h"

using namespace morphkit;
using Catch::Contains;

namespace {

// A map naming joint j "bvh_<j>", with an optional scale.
nlohmann::json full_map() {
  nlohmann::json map = {
      {"type", "joint_map"}, {"version", 1}, {"joints", nlohmann::json::object()}};
  for (int j = 0; j < kJointCount; ++j)
    map["joints"][std::string(kJointNames[j])] = "bvh_" + std::to_string(j);
  return map;
}

std::string error_of(const nlohmann::json& map) {
  test::ScratchDir dir;
  test::write_file(dir.path("map.json"), map.dump());
  BvhOptions o;
  return test::format_error_message([&] { read_joint_map_json(dir.path("map.json"), o); });
}

}  // namespace

TEST_CASE("json joint map: every Kinect joint's BVH name in SDK order, and the scale",
          "[formats][posture]") {
  test::ScratchDir dir;
  nlohmann::json map = full_map();
  map["scale"] = 0.025;
  test::write_file(dir.path("map.json"), map.dump(2));
  BvhOptions o;
  o.joint_map = {"stale"};
  read_joint_map_json(dir.path("map.json"), o);
  REQUIRE(o.joint_map.size() == static_cast<std::size_t>(kJointCount));
  for (int j = 0; j < kJointCount; ++j) CHECK(o.joint_map[j] == "bvh_" + std::to_string(j));
  CHECK(o.scale == 0.025);
  // Without a scale the options keep theirs; reading again replaces the map, not appends.
  test::write_file(dir.path("plain.json"), full_map().dump());
  o.scale = 0.5;
  read_joint_map_json(dir.path("plain.json"), o);
  CHECK(o.scale == 0.5);
  CHECK(o.joint_map.size() == static_cast<std::size_t>(kJointCount));
  CHECK(o.distance == MocapPlacement{}.distance);  // placement untouched
}

TEST_CASE("json joint map: unknown, missing and wrongly typed joints name the JSON path",
          "[formats][posture]") {
  nlohmann::json bad = full_map();
  bad["joints"]["Nose"] = "nose";
  CHECK_THAT(error_of(bad), Contains("map.json: joints.Nose: unknown Kinect joint"));
  bad = full_map();
  bad["joints"].erase("HandLeft");
  CHECK_THAT(error_of(bad), Contains("map.json: joints: missing field \"HandLeft\""));
  bad = full_map();
  bad["joints"]["Head"] = 3;
  CHECK_THAT(error_of(bad), Contains("map.json: joints.Head: expected a string"));
  bad = full_map();
  bad["joints"] = nlohmann::json::array();
  CHECK_THAT(error_of(bad), Contains("map.json: joints: expected an object"));
  bad.erase("joints");
  CHECK_THAT(error_of(bad), Contains("map.json: missing field \"joints\""));
}

TEST_CASE("json joint map: type, version and scale are checked", "[formats][posture]") {
  nlohmann::json bad = full_map();
  bad["type"] = "kinect_joint_map";
  CHECK_THAT(error_of(bad), Contains("map.json: type: expected \"joint_map\""));
  bad = full_map();
  bad["version"] = 2;
  CHECK_THAT(error_of(bad), Contains("map.json: version: unsupported version 2"));
  bad.erase("version");
  CHECK_THAT(error_of(bad), Contains("map.json: missing field \"version\""));
  for (const double scale : {0.0, -1.0}) {
    bad = full_map();
    bad["scale"] = scale;
    CHECK_THAT(error_of(bad), Contains("map.json: scale: must be > 0"));
  }
  bad = full_map();
  bad["scale"] = "1";
  CHECK_THAT(error_of(bad), Contains("map.json: scale: expected a number"));
  CHECK_THAT(error_of(nlohmann::json::array()), Contains("map.json: expected an object"));
  test::ScratchDir dir;
  BvhOptions o;
  CHECK_THAT(test::format_error_message([&] { read_joint_map_json(dir.path("none.json"), o); }),
             Contains(dir.path("none.json") + ": cannot open"));
  test::write_file(dir.path("broken.json"), "{\"type\": ");
  CHECK_THAT(test::format_error_message([&] { read_joint_map_json(dir.path("broken.json"), o); }),
             Contains(dir.path("broken.json") + ": not valid JSON"));
}
