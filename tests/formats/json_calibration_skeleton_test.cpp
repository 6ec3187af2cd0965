// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_calibration_skeleton.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/errors.h"
#include "formats/format_test_support.h"

using namespace morphkit;
using Catch::Contains;

namespace {

CalibrationSkeleton random_skeleton(unsigned seed, bool posture) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  CalibrationSkeleton s;
  for (int j = 0; j < kJointCount; ++j) {
    s.joints.row(j) << u(rng), u(rng) * 1e-7;
    if (posture) s.posture.row(j) << u(rng) / 1e3, u(rng), -u(rng) * 1e5;
  }
  s.has_posture = posture;
  if (seed % 2) s.image_width = 640 + static_cast<int>(seed), s.image_height = 480;
  return s;
}

std::string written(const CalibrationSkeleton& s) {
  std::ostringstream out;
  write_calibration_skeleton_json(out, s);
  return out.str();
}

CalibrationSkeleton reread(const std::string& text) {
  std::istringstream in(text);
  return read_calibration_skeleton_json(in, "cal.json");
}

std::string error_of(const std::string& text) {
  return test::format_error_message([&] { reread(text); });
}

}  // namespace

TEST_CASE("calibration skeleton json: write then read is exact, with and without a posture",
          "[formats][posture]") {
  for (unsigned seed = 0; seed < 12; ++seed) {
    const CalibrationSkeleton s = random_skeleton(seed, seed % 3 != 0);
    INFO("seed " << seed);
    const std::string text = written(s);
    const CalibrationSkeleton back = reread(text);
    CHECK(back.joints == s.joints);
    CHECK(back.has_posture == s.has_posture);
    if (s.has_posture) CHECK(back.posture == s.posture);
    CHECK(back.image_width == s.image_width);
    CHECK(back.image_height == s.image_height);
    CHECK(written(back) == text);  // deterministic bytes
  }
}

TEST_CASE("calibration skeleton json: the layout, joints keyed by name in SDK order",
          "[formats][posture]") {
  CalibrationSkeleton s = random_skeleton(1, true);
  s.joints(0, 0) = -0.0;
  const std::string text = written(s);
  CHECK_THAT(text, Catch::StartsWith("{\n  \"type\": \"calibration_skeleton\",\n  \"version\": 1,\n"
                                     "  \"image_size\": [641, 480],\n  \"joints\": {\n"
                                     "    \"HipCenter\": [0, "));
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  std::vector<std::string> keys, joints;
  for (const auto& item : j.items()) keys.push_back(item.key());
  CHECK(keys == std::vector<std::string>{"type", "version", "image_size", "joints", "posture"});
  for (const auto& item : j["posture"].items()) joints.push_back(item.key());
  REQUIRE(joints.size() == static_cast<std::size_t>(kJointCount));
  for (int k = 0; k < kJointCount; ++k) CHECK(joints[k] == kJointNames[k]);
  CHECK(j["posture"]["Head"].size() == 3);
  CHECK(j["joints"]["Head"].size() == 2);
  // Without a size or a posture neither key is written.
  s.has_posture = false, s.image_width = 0;
  const nlohmann::json plain = nlohmann::json::parse(written(s));
  CHECK_FALSE(plain.contains("image_size"));
  CHECK_FALSE(plain.contains("posture"));
}

TEST_CASE("calibration skeleton json: the writer refuses non-finite coordinates it would write",
          "[formats][posture]") {
  CalibrationSkeleton s = random_skeleton(2, true);
  s.joints(5, 1) = INFINITY;
  std::ostringstream out;
  CHECK_THROWS_AS(write_calibration_skeleton_json(out, s), InvalidInput);
  s = random_skeleton(2, true);
  s.posture(7, 2) = NAN;
  CHECK_THROWS_AS(write_calibration_skeleton_json(out, s), InvalidInput);
  CHECK(out.str().empty());
  s.has_posture = false;  // an unused posture is not written, so not checked
  CHECK_NOTHROW(write_calibration_skeleton_json(out, s));
}

TEST_CASE("calibration skeleton json: the reader names the JSON path of the problem",
          "[formats][posture]") {
  const nlohmann::json good = nlohmann::json::parse(written(random_skeleton(3, true)));
  const auto message = [](const nlohmann::json& bad) { return error_of(bad.dump()); };
  nlohmann::json bad = good;
  bad["joints"].erase("HandLeft");
  CHECK_THAT(message(bad), Contains("cal.json: joints.HandLeft: missing"));
  bad = good;
  bad["posture"]["Nose"] = {0, 0, 0};
  CHECK_THAT(message(bad), Contains("cal.json: posture.Nose: unknown joint (Kinect v1 names"));
  bad = good;
  bad["joints"]["Head"] = {1, 2, 3};
  CHECK_THAT(message(bad), Contains("cal.json: joints.Head: expected 2 elements, got 3"));
  bad = good;
  bad["posture"]["Spine"][2] = "x";
  CHECK_THAT(message(bad), Contains("cal.json: posture.Spine[2]: expected a number"));
  bad = good;
  bad["type"] = "compatible_mesh";
  CHECK_THAT(
      message(bad),
      Contains("cal.json: type: expected \"calibration_skeleton\", got \"compatible_mesh\""));
  bad = good;
  bad["version"] = 2;
  CHECK_THAT(message(bad), Contains("cal.json: version: unsupported version 2"));
  bad = good;
  bad.erase("version");
  CHECK_THAT(message(bad), Contains("cal.json: missing field \"version\""));
  bad = good;
  bad.erase("joints");
  CHECK_THAT(message(bad), Contains("cal.json: missing field \"joints\""));
  bad = good;
  bad["image_size"] = {640, 0};
  CHECK_THAT(message(bad), Contains("cal.json: image_size[1]: integer 0 out of range"));
  bad["image_size"] = {640};
  CHECK_THAT(message(bad), Contains("cal.json: image_size: expected 2 elements, got 1"));
  bad = good;
  bad["joints"] = nlohmann::json::array();
  CHECK_THAT(message(bad), Contains("cal.json: joints: expected an object"));
  CHECK_THAT(error_of("[1, 2]"), Contains("cal.json: expected an object"));
  CHECK_THAT(error_of("{"), Contains("cal.json: not valid JSON"));
  CHECK_THAT(error_of(""), Contains("cal.json: not valid JSON"));
  // The size limit: one byte over is refused before parsing.
  CHECK_THAT(error_of(std::string(kMaxCalibrationSkeletonJsonBytes + 1, ' ')),
             Contains("cal.json: file over the size limit of 1 MiB"));
}
