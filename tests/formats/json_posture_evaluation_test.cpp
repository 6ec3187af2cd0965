// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_posture_evaluation.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace morphkit;

namespace {

std::string written(const std::string& truth, const std::vector<EvaluatedPostures>& inputs) {
  std::ostringstream o;
  write_posture_evaluation_json(o, truth, inputs);
  return o.str();
}

// A profile with every joint and frame at a given error, metres.
PostureErrorProfile profile(double overall, double joint, std::vector<double> frames) {
  PostureErrorProfile p;
  p.overall = overall;
  p.joints.setConstant(joint);
  p.frames = std::move(frames);
  return p;
}

}  // namespace

TEST_CASE("posture evaluation json: cm values in a fixed layout", "[formats][posture]") {
  std::vector<Skeleton> a(3, Skeleton::Zero()), b(3, Skeleton::Zero());
  b[1].row(4) << 0.2, 0, 0;  // 20 cm on one joint of one frame
  const std::vector<EvaluatedPostures> inputs = {{"a.csv", posture_error_profile(a, b)},
                                                 {"b.csv", posture_error_profile(b, b)}};
  const std::string text = written("truth.csv", inputs);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  CHECK(j["type"] == "posture_evaluation");
  CHECK(j["frames"] == 3);
  CHECK(j["inputs"][0]["error_cm"] == Approx(20.0 / 60).margin(1e-4));
  CHECK(j["inputs"][0]["joints_cm"]["ShoulderLeft"] == Approx(20.0 / 3).margin(1e-4));
  CHECK(j["inputs"][0]["frames_cm"][1] == 1.0);
  CHECK(j["inputs"][1]["error_cm"] == 0);
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  CHECK(keys == std::vector<std::string>{"type", "version", "truth", "frames", "inputs"});
  CHECK(written("truth.csv", inputs) == text);
}

TEST_CASE("posture evaluation json: errors in cm rounded to 1e-4, joints in SDK order",
          "[formats][posture]") {
  const std::string text =
      written("t.csv", {{"x.csv", profile(0.0123456789, 0.00005, {0.5, 0.00000049, -0.0})}});
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  const auto& input = j["inputs"][0];
  CHECK(input["error_cm"] == 1.2346);
  CHECK(input["frames_cm"] == nlohmann::ordered_json::array({50, 0, 0}));
  std::vector<std::string> joints;
  for (const auto& item : input["joints_cm"].items()) {
    joints.push_back(item.key());
    CHECK(item.value() == 0.005);
  }
  REQUIRE(joints.size() == static_cast<std::size_t>(kJointCount));
  for (int k = 0; k < kJointCount; ++k) CHECK(joints[k] == kJointNames[k]);
  std::vector<std::string> fields;
  for (const auto& item : input.items()) fields.push_back(item.key());
  CHECK(fields == std::vector<std::string>{"file", "error_cm", "joints_cm", "frames_cm"});
  CHECK(text.find("-0") == std::string::npos);
  CHECK(text.find("\"error_cm\": 1.2346,") != std::string::npos);
}

TEST_CASE("posture evaluation json: no inputs, and file names that need escaping",
          "[formats][posture]") {
  const nlohmann::ordered_json empty = nlohmann::ordered_json::parse(written("truth.csv", {}));
  CHECK(empty["frames"] == 0);
  CHECK(empty["inputs"] == nlohmann::ordered_json::array());
  const std::string odd = "dir \"x\"\\a\tb.csv";
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(
      written(odd, {{odd, profile(0, 0, {})}, {"second.csv", profile(0.01, 0.01, {0.01})}}));
  CHECK(j["truth"] == odd);
  CHECK(j["inputs"][0]["file"] == odd);
  CHECK(j["inputs"][0]["frames_cm"] == nlohmann::ordered_json::array());
  CHECK(j["inputs"][1]["error_cm"] == 1);
  CHECK(j["frames"] == 0);  // the first input's frame count
}
