// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/bvh.h"

#include <cmath>

#include "formats/format_test_support.h"
#include "formats/json_joint_map.h"

using Catch::Detail::Approx;
using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

namespace {

// A CMU-named skeleton: every joint one unit above its parent except the arms and legs, which
// run along x; the root turns 90 degrees about y in the second frame.
std::string cmu_like(const std::string& frame2) {
  const char* names[] = {"Chest", "Neck", "Head"};
  std::string h =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition "
      "Zposition Zrotation Yrotation Xrotation\n";
  for (const char* n : names)
    h += std::string(" JOINT ") + n + "\n {\n OFFSET 0 1 0\n CHANNELS 0\n";
  h += " End Site\n { OFFSET 0 1 0 }\n }\n }\n }\n";
  for (const char* side : {"Left", "Right"}) {
    const std::string s(side), sign = s == "Left" ? "" : "-";
    const std::string l = s == "Left" ? "l" : "r";
    h += " JOINT " + s + "Shoulder\n { OFFSET " + sign + "1 0 0\n CHANNELS 0\n JOINT " + s +
         "Elbow\n { OFFSET " + sign + "1 0 0\n CHANNELS 0\n JOINT " + s + "Wrist\n { OFFSET " +
         sign + "1 0 0\n CHANNELS 0\n JOINT " + l + "hand\n { OFFSET " + sign +
         "1 0 0\n CHANNELS 0\n End Site\n { OFFSET 0 0 0 }\n }\n }\n }\n }\n";
    h += " JOINT " + s + "Hip\n { OFFSET " + sign + "1 0 0\n CHANNELS 0\n JOINT " + s +
         "Knee\n { OFFSET 0 -1 0\n CHANNELS 0\n JOINT " + s + "Ankle\n { OFFSET 0 -1 0\n " +
         "CHANNELS 0\n JOINT " + s +
         "Toe\n { OFFSET 0 0 1\n CHANNELS 0\n End Site\n { OFFSET 0 0 1 }\n" + " }\n }\n }\n }\n";
  }
  return h + "}\nMOTION\nFrames: 2\nFrame Time: 0.0333333333333333\n0 10 0 0 0 0\n" + frame2 + "\n";
}

}  // namespace

TEST_CASE("bvh: forward kinematics, unit scale and placement of a CMU-named skeleton",
          "[formats][posture]") {
  ScratchDir dir;
  test::write_file(dir.path("a.bvh"), cmu_like("0 10 0 0 90 0"));
  BvhOptions o;
  o.scale = 1;
  const SkeletonSequence s = read_bvh_skeletons(dir.path("a.bvh"), o);
  REQUIRE(s.skeletons.size() == 2);
  const Skeleton& a = s.skeletons[0];
  // Bone lengths survive; HipCenter at (0, ?, distance); the head above it.
  CHECK((a.row(3) - a.row(0)).norm() == Approx(3));
  CHECK(a(0, 2) == Approx(o.distance));
  CHECK(a(3, 1) > a(0, 1));
  // Turned 90 degrees about y in frame 2: the left shoulder moves from the x axis to the z axis.
  const Eigen::RowVector3d d0 = a.row(4) - a.row(0),
                           d1 = s.skeletons[1].row(4) - s.skeletons[1].row(0);
  CHECK(std::abs(d0.x()) == Approx(1));
  CHECK(std::abs(d1.z()) == Approx(1));
  CHECK(std::abs(d1.x()) < 1e-9);
}

TEST_CASE("bvh: malformed files are one-line errors with the line", "[formats][posture]") {
  ScratchDir dir;
  test::write_file(dir.path("b.bvh"), cmu_like("0 10 0 0 nope 0"));
  CHECK_THAT(format_error_message([&] { read_bvh_skeletons(dir.path("b.bvh")); }),
             Catch::Matches(".*b\\.bvh: line [0-9]+: expected a number, got 'nope'"));
  std::string unknown = cmu_like("0 10 0 0 0 0");
  unknown.replace(unknown.find("Head"), 4, "Skull");
  test::write_file(dir.path("c.bvh"), unknown);
  CHECK_THAT(format_error_message([&] { read_bvh_skeletons(dir.path("c.bvh")); }),
             Catch::Contains("unknown skeleton"));
}

TEST_CASE("bvh: the shared Bandai-Namco and CMU files read at 30 Hz in metres",
          "[formats][posture][data]") {
  const std::string root = std::string(MORPHKIT_SHARED_DATA_DIR) + "/mocap/";
  for (const char* f : {"bandai_namco/dataset-1_walk_normal_001.bvh", "cmu/131_01.bvh"}) {
    if (!std::ifstream(root + f)) {
      WARN("skipped: " << root + f << " is absent (../shared/data not available)");
      continue;
    }
    const SkeletonSequence s = read_bvh_skeletons(root + f);
    CHECK(s.times[1] == Approx(1 / 30.0));
    const BoneLengths l = bone_lengths(s.skeletons[0]);
    CHECK(l[13] > 0.3);  // thigh, metres
    CHECK(l[13] < 0.6);
    CHECK(l.tail(kJointCount - 1).minCoeff() > 0.01);
  }
}

TEST_CASE("bvh: a joint map file renames the joints and sets the scale", "[formats][posture]") {
  ScratchDir dir;
  std::string renamed = cmu_like("0 10 0 0 0 0");
  renamed.replace(renamed.find("Head"), 4, "Skull");
  test::write_file(dir.path("a.bvh"), renamed);
  const char* cmu[] = {"Hips",       "Chest",     "Neck",      "Skull",         "LeftShoulder",
                       "LeftElbow",  "LeftWrist", "lhand",     "RightShoulder", "RightElbow",
                       "RightWrist", "rhand",     "LeftHip",   "LeftKnee",      "LeftAnkle",
                       "LeftToe",    "RightHip",  "RightKnee", "RightAnkle",    "RightToe"};
  std::string map = "{\"type\": \"joint_map\", \"version\": 1, \"scale\": 0.5, \"joints\": {";
  for (int j = 0; j < kJointCount; ++j) {
    map += (j ? ", \"" : "\"") + std::string(kJointNames[j]) + "\": \"" + cmu[j] + "\"";
  }
  test::write_file(dir.path("map.json"), map + "}}");
  BvhOptions o;
  read_joint_map_json(dir.path("map.json"), o);
  CHECK(o.scale == 0.5);
  const SkeletonSequence s = read_bvh_skeletons(dir.path("a.bvh"), o);
  CHECK((s.skeletons[0].row(3) - s.skeletons[0].row(0)).norm() == Approx(1.5));

  o.joint_map[3] = "Head";
  CHECK_THAT(format_error_message([&] { read_bvh_skeletons(dir.path("a.bvh"), o); }),
             Catch::Contains("no BVH joint 'Head' for Head"));
}
