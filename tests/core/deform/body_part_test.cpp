// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/body_part.h"

#include <catch2/catch.hpp>
#include <set>
#include <string>

#include "core/errors.h"
#include "core/posture/skeleton.h"

using namespace morphkit;

TEST_CASE("body part: bones map to the ten parts", "[deform]") {
  CHECK(body_part_of_bone(joint_index("Spine")) == body_part::torso);
  CHECK(body_part_of_bone(joint_index("ShoulderLeft")) == body_part::torso);
  CHECK(body_part_of_bone(joint_index("HipRight")) == body_part::torso);
  CHECK(body_part_of_bone(joint_index("Head")) == body_part::head);
  CHECK(body_part_of_bone(joint_index("ElbowRight")) == body_part::upper_arm_right);
  CHECK(body_part_of_bone(joint_index("HandRight")) == body_part::forearm_right);
  CHECK(body_part_of_bone(joint_index("FootLeft")) == body_part::shin_left);
  CHECK(body_part_of_bone(joint_index("KneeLeft")) == body_part::thigh_left);
  CHECK(body_part_name(body_part::forearm_right) == "forearm_right");
  CHECK(body_part_name(kBodyPartCount - 1) == "shin_right");
  CHECK_THROWS_AS(body_part_of_bone(0), InvalidInput);
  CHECK_THROWS_AS(body_part_of_bone(kJointCount), InvalidInput);
  CHECK_THROWS_AS(body_part_name(kBodyPartCount), InvalidInput);
}

TEST_CASE("body part: every part has a bone and a distinct snake_case name", "[deform]") {
  std::set<int> parts;
  for (int j = 1; j < kJointCount; ++j) {
    const int part = body_part_of_bone(j);
    CHECK(part >= 0);
    CHECK(part < kBodyPartCount);
    parts.insert(part);
    // Mirror symmetry: the bone of joint "XLeft" has the part of "XRight" with left for right.
    std::string joint(kJointNames[j]), name(body_part_name(part));
    const auto left = joint.find("Left");
    if (left != std::string::npos) {
      const int mirror = joint_index(joint.substr(0, left) + "Right");
      std::string expected(body_part_name(body_part_of_bone(mirror)));
      const auto right = expected.find("right");
      if (right != std::string::npos) expected.replace(right, 5, "left");
      CHECK(name == expected);
    }
  }
  CHECK(parts.size() == static_cast<std::size_t>(kBodyPartCount));
  std::set<std::string> names;
  for (int part = 0; part < kBodyPartCount; ++part) {
    const std::string name(body_part_name(part));
    CHECK(name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos);
    names.insert(name);
  }
  CHECK(names.size() == static_cast<std::size_t>(kBodyPartCount));
  CHECK_THROWS_AS(body_part_name(-1), InvalidInput);
}
