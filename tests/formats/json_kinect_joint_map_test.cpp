// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_kinect_joint_map.h"

#include <catch2/catch.hpp>

#include "formats/format_test_support.h"

using namespace morphkit;
using Catch::Contains;

namespace {

const std::string kMap = R"({
  "type": "kinect_joint_map",
  "version": 1,
  "from": "azure",
  "joints": {
    "Spine": "Head",
    "Head":  "Nose"
  }
})";

KinectJointMap read_text(const test::ScratchDir& dir, const std::string& text) {
  test::write_file(dir.path("map.json"), text);
  return read_kinect_joint_map_json(dir.path("map.json"));
}

std::string error_of(const std::string& text) {
  test::ScratchDir dir;
  return test::format_error_message([&] { read_text(dir, text); });
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("kinect joint map json: entries with the line and column of their source name",
          "[formats][posture]") {
  test::ScratchDir dir;
  const KinectJointMap map = read_text(dir, kMap);
  CHECK(map.file == dir.path("map.json"));
  CHECK(map.from == "azure");
  REQUIRE(map.joints.size() == 2);
  // By Kinect joint name; "Head" is found as a key, not as Spine's value on the line above.
  CHECK(map.joints[0].kinect == 3);
  CHECK(map.joints[0].source == "Nose");
  CHECK(map.joints[0].line == 7);
  CHECK(map.joints[0].column == 14);
  CHECK(map.joints[1].kinect == 1);
  CHECK(map.joints[1].source == "Head");
  CHECK(map.joints[1].line == 6);
  CHECK(map.joints[1].column == 14);
}

TEST_CASE("kinect joint map json: \"from\" is optional, and so is every joint",
          "[formats][posture]") {
  test::ScratchDir dir;
  const KinectJointMap map =
      read_text(dir, R"({"type": "kinect_joint_map", "version": 1, "joints": {}})");
  CHECK(map.from.empty());
  CHECK(map.joints.empty());
  // A key written with escapes is read; its place is then unknown (line 1, column 1).
  const KinectJointMap escaped = read_text(
      dir,
      "{\"type\": \"kinect_joint_map\", \"version\": 1,\n \"joints\": {\"Hea\\u0064\": \"X\"}}");
  REQUIRE(escaped.joints.size() == 1);
  CHECK(escaped.joints[0].kinect == 3);
  CHECK(escaped.joints[0].line == 1);
  CHECK(escaped.joints[0].column == 1);
}

TEST_CASE("kinect joint map json: an unknown Kinect joint is located in the file",
          "[formats][posture]") {
  CHECK_THAT(error_of(replaced(kMap, "\"Head\":", "\"Nose\":")),
             Catch::EndsWith("map.json: line 7, column 5: joints.Nose: unknown Kinect joint"));
  CHECK_THAT(error_of(replaced(kMap, "\"Head\":", "\"No\\u0073e\":")),
             Catch::EndsWith("map.json: joints.Nose: unknown Kinect joint"));
}

TEST_CASE("kinect joint map json: wrong types, type, version and size are FormatErrors",
          "[formats][posture]") {
  CHECK_THAT(error_of(replaced(kMap, "\"Nose\"", "7")),
             Contains("map.json: joints.Head: expected a string"));
  CHECK_THAT(error_of(replaced(kMap, "\"azure\"", "2")),
             Contains("map.json: from: expected a string"));
  CHECK_THAT(error_of(replaced(kMap, "\"kinect_joint_map\"", "\"joint_map\"")),
             Contains("map.json: type: expected \"kinect_joint_map\""));
  CHECK_THAT(error_of(replaced(kMap, "\"version\": 1", "\"version\": 3")),
             Contains("map.json: version: unsupported version 3"));
  CHECK_THAT(error_of(replaced(kMap, "\"version\": 1,", "")),
             Contains("map.json: missing field \"version\""));
  CHECK_THAT(error_of("{\"type\": \"kinect_joint_map\", \"version\": 1, \"joints\": [1]}"),
             Contains("map.json: joints: expected an object"));
  CHECK_THAT(error_of("{\"type\": \"kinect_joint_map\", \"version\": 1}"),
             Contains("map.json: missing field \"joints\""));
  CHECK_THAT(error_of("{"), Contains("map.json: not valid JSON"));
  CHECK_THAT(error_of(kMap + std::string(1 << 20, ' ')),
             Contains("map.json: file over the size limit of 1 MiB"));
  CHECK_THAT(test::format_error_message([] { read_kinect_joint_map_json("/nonexistent/m.json"); }),
             Contains("/nonexistent/m.json: cannot open"));
}
