// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/kinect_recording.h"

#include <cmath>
#include <filesystem>

#include "formats/format_test_support.h"
#include "formats/msr_action3d_skeletons.h"
#include "formats/utkinect_skeletons.h"

using Catch::Detail::Approx;
using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

namespace {

const std::string kData = std::string(MORPHKIT_TESTDATA_DIR) + "/skeleton-convert/";
const std::string kShared = std::string(MORPHKIT_SHARED_DATA_DIR) + "/kinect/";

SkeletonSequence read(const std::string& file, const std::string& from,
                      const std::string& map = "") {
  KinectRecordingOptions o;
  o.from = from;
  o.joint_map = map;
  return read_kinect_recording(file, o);
}

// What a converted real recording should look like: a standing person 1.5-4.5 m away.
void check_plausible(const std::string& name, const SkeletonSequence& s) {
  REQUIRE(!s.skeletons.empty());
  for (std::size_t i = 1; i < s.times.size(); ++i) REQUIRE(s.times[i] > s.times[i - 1]);
  const Skeleton& a = s.skeletons.front();
  const BoneLengths l = bone_lengths(a);
  WARN(name << ": " << s.skeletons.size() << " frames over " << s.times.back() - s.times.front()
            << " s; head " << a(3, 1) - std::min(a(15, 1), a(19, 1)) << " m above the feet, "
            << "HipCenter z " << a(0, 2) << " m; thigh " << l[13] << ", upper arm " << l[5]
            << ", shin " << l[14] << " m; ShoulderLeft x " << a(4, 0) << " < ShoulderRight x "
            << a(8, 0));
  CHECK(a(3, 1) - std::min(a(15, 1), a(19, 1)) > 1.2);
  CHECK(a(3, 1) - std::min(a(15, 1), a(19, 1)) < 1.9);
  CHECK(a(0, 2) > 1.5);
  CHECK(a(0, 2) < 4.5);
  CHECK(l[13] > 0.25);
  CHECK(l[13] < 0.6);
  CHECK(a(4, 0) < a(8, 0));  // facing the camera, the subject's left is at -x
}

}  // namespace

TEST_CASE("kinect recording: Kinect v2 rows, 25 joints onto 20, states from TrackingState",
          "[formats][posture]") {
  const SkeletonSequence s = read(kData + "kinect2.txt", "kinect2");
  REQUIRE(s.skeletons.size() == 3);
  CHECK(s.frames[2] == 2);
  CHECK(s.times[1] == Approx(1 / 30.0));
  CHECK(s.skeletons[0](2, 1) == Approx(0.42));          // ShoulderCenter: SpineShoulder, not Neck
  CHECK(s.skeletons[0](3, 1) == Approx(0.65));          // Head
  CHECK(s.skeletons[2](7, 1) == Approx(-0.15 + 0.06));  // HandLeft rises
  CHECK(s.states[0][15] == 1);                          // FootLeft inferred
  CHECK(s.states[1].minCoeff() == 1);  // ThumbRight, not tracked there, is not mapped
  check_plausible("kinect2.txt", s);
}

TEST_CASE("kinect recording: Azure Kinect rows, millimetres, y down, confidence levels",
          "[formats][posture]") {
  const SkeletonSequence s = read(kData + "azure.csv", "azure");
  REQUIRE(s.skeletons.size() == 3);
  CHECK(s.times[0] == Approx(0.5));
  const Skeleton& a = s.skeletons[0];
  CHECK(a(0, 1) == Approx(-0.1));   // Pelvis, metres, y up
  CHECK(a(4, 0) == Approx(-0.18));  // ShoulderLeft at -x as in Kinect v1
  CHECK(a(2, 1) == Approx(0.5));    // ShoulderCenter: Neck
  CHECK(s.states[0][11] == 1);      // HandRight: low confidence
  CHECK(s.states[0][3] == 2);       // Head: high
  check_plausible("azure.csv", s);
  // A joint map overrides two entries.
  const SkeletonSequence m = read(kData + "azure.csv", "azure", kData + "joint_map.json");
  CHECK(m.skeletons[0](2, 1) == Approx(0.42));   // SpineChest
  CHECK(m.skeletons[0](7, 1) == Approx(-0.22));  // HandTipLeft
}

TEST_CASE("kinect recording: bad rows and joint maps name the file, line and column",
          "[formats][posture]") {
  CHECK_THAT(format_error_message([] { read(kData + "kinect2_field_count.txt", "kinect2"); }),
             Catch::Contains("kinect2_field_count.txt: line 3: expected 101 fields (time and 25 "
                             "joints of x y z confidence), got 100"));
  CHECK_THAT(format_error_message([] { read(kData + "azure_inf.csv", "azure"); }),
             Catch::Contains("azure_inf.csv: line 3: column 35 (HandLeft_y): not a finite "
                             "number: 'inf'"));
  CHECK_THAT(
      format_error_message(
          [] { read(kData + "azure.csv", "azure", kData + "joint_map_unknown_source.json"); }),
      Catch::Contains("joint_map_unknown_source.json: line 7, column 17: joints.HandLeft: no "
                      "Azure Kinect joint 'FingerLeft'"));
  CHECK_THAT(
      format_error_message(
          [] { read(kData + "azure.csv", "azure", kData + "joint_map_unknown_kinect.json"); }),
      Catch::Contains("joint_map_unknown_kinect.json: line 7, column 5: joints.Nose: unknown "
                      "Kinect joint"));
  CHECK_THAT(format_error_message(
                 [] { read(kData + "kinect2.txt", "kinect2", kData + "joint_map.json"); }),
             Catch::Contains("joint_map.json: from: the map is for 'azure', not 'kinect2'"));
  ScratchDir dir;
  std::string rows = test::read_file(kData + "kinect2.txt");
  rows.replace(rows.find(" 2\n0.0333333"), 3, " 7\n");
  test::write_file(dir.path("state.txt"), rows);
  CHECK_THAT(format_error_message([&] { read(dir.path("state.txt"), "kinect2"); }),
             Catch::Matches(".*state\\.txt: line 3: column 101 \\(ThumbRight_confidence\\): "
                            "confidence 7 is not one of 0\\.\\.2"));
  rows = test::read_file(kData + "kinect2.txt");
  rows.replace(rows.find("\n0.0666667"), 10, "\n0.0333333");
  test::write_file(dir.path("time.txt"), rows);
  CHECK_THAT(format_error_message([&] { read(dir.path("time.txt"), "kinect2"); }),
             Catch::Contains("line 5: column 1 (time): time 0.0333333 is not after the "
                             "previous row's 0.0333333"));
  CHECK_THAT(format_error_message([] { read(kData + "kinect2.txt", "kinect3"); }),
             Catch::Contains("unknown recording format 'kinect3'"));
  CHECK_THAT(format_error_message(
                 [] { read(kData + "kinect2.txt", "utkinect", kData + "joint_map.json"); }),
             Catch::Contains("a joint map applies to kinect2 and azure recordings only"));
}

TEST_CASE("kinect recording: UTKinect is read with increasing frames, MSR Action3D at 15 Hz",
          "[formats][posture]") {
  ScratchDir dir;
  std::string joints;
  for (int j = 0; j < kJointCount; ++j) joints += " 0.1 0.2 3";
  test::write_file(dir.path("j.txt"), "10" + joints + "\n12" + joints + "\n12" + joints + "\n");
  CHECK(read(dir.path("j.txt"), "utkinect").frames == std::vector<long long>{10, 12});
  UtkinectOptions u;
  u.increasing = true, u.rate = 5;
  KinectRecordingOptions o;
  o.from = "utkinect", o.rate = 5;
  CHECK(read_kinect_recording(dir.path("j.txt"), o).times ==
        read_utkinect_skeletons(dir.path("j.txt"), u).times);
  std::string msr;
  for (int line = 0; line < 40; ++line) msr += "1 2 3 1\n";
  test::write_file(dir.path("m.txt"), msr);
  CHECK(read(dir.path("m.txt"), "msr-action3d").times ==
        read_msr_action3d_skeletons(dir.path("m.txt"), 15).times);
  o.from = "msr-action3d", o.rate = 30;
  CHECK(read_kinect_recording(dir.path("m.txt"), o).times ==
        read_msr_action3d_skeletons(dir.path("m.txt"), 30).times);
}

TEST_CASE("kinect recording: the shared UTKinect and MSR Action3D files",
          "[formats][posture][data]") {
  for (const auto& [file, from] :
       {std::pair<std::string, std::string>{"utkinect/joints_s01_e01.txt", "utkinect"},
        {"msr_action3d/a01_s01_e01_skeleton3D.txt", "msr-action3d"},
        {"msr_action3d/a19_s02_e01_skeleton3D.txt", "msr-action3d"}}) {
    if (!std::filesystem::exists(kShared + file)) {
      WARN("skipped: " << kShared + file << " is absent (../shared/data not available)");
      continue;
    }
    check_plausible(file, read(kShared + file, from));
  }
}
