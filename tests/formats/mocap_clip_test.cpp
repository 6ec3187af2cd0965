// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/mocap_clip.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <Eigen/Geometry>

#include "formats/format_test_support.h"

using Catch::Detail::Approx;
using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

namespace {

const std::string kClips = std::string(MORPHKIT_TESTDATA_DIR) + "/posture/clips/";

// Prints and checks what a clip read from real data should look like in Kinect camera space.
void check_plausible(const std::string& name, const SkeletonSequence& s) {
  REQUIRE(s.skeletons.size() > 10);
  const Skeleton& a = s.skeletons.front();
  const BoneLengths l = bone_lengths(a);
  std::ostringstream bones;
  bones.precision(3);
  for (int j = 1; j < kJointCount; ++j) bones << " " << kJointNames[j] << " " << l[j];
  const double feet = std::min(a(15, 1), a(19, 1));
  // Standing height: head joint (the head's centre on a Kinect) to the floor, plus ~10 cm.
  const double height = a(3, 1) - feet;
  const Eigen::Vector3d left = (a.row(4) - a.row(8) + a.row(12) - a.row(16)).transpose();
  Eigen::Vector3d forward = left.cross(Eigen::Vector3d::UnitY());
  forward.y() = 0;
  forward.normalize();
  double hands = 0, foot_range = 0;
  for (const Skeleton& k : s.skeletons) {
    hands = std::max(hands, (k.row(7) - a.row(7)).norm());
    hands = std::max(hands, (k.row(11) - a.row(11)).norm());
    foot_range = std::max(foot_range, (k.row(15) - a.row(15)).norm());
    foot_range = std::max(foot_range, (k.row(19) - a.row(19)).norm());
  }
  WARN(name << ": " << s.skeletons.size() << " frames; head " << height
            << " m above the feet; first-frame forward (" << forward.x() << ", " << forward.z()
            << "); root z " << a(0, 2) << "; hands move " << hands << " m, feet " << foot_range
            << " m; bones (m):" << bones.str());
  // The head joint is the skull base (CMU BVH, Bandai-Namco) to the top of the head (V3D
  // markers): 1.2-1.8 m above the feet for a person of 1.5-1.9 m.
  CHECK(height > 1.2);
  CHECK(height < 1.8);
  CHECK(a(3, 1) > a(0, 1));
  CHECK(a(0, 1) > feet + 0.6);
  CHECK(a(0, 2) == Approx(3));
  CHECK(forward.z() < -0.7);  // within 45 degrees of facing the camera
  CHECK(hands > 0.05);        // every clip moves the hands; only some move the feet (walks)
  CHECK(l[13] > 0.3);         // thigh
  CHECK(l[13] < 0.6);
  CHECK(l[5] > 0.2);  // upper arm
  CHECK(l[5] < 0.4);
  CHECK(l.tail(kJointCount - 1).minCoeff() > 0.01);
}

}  // namespace

TEST_CASE("mocap clip: dispatch by extension, the ASF beside an AMC", "[formats][posture]") {
  MocapClipOptions o;
  o.source_rate = 30;
  CHECK(read_mocap_clip(kClips + "tiny.amc", o).skeletons.size() == 5);
  CHECK(read_mocap_clip(kClips + "tiny.v3d", o).skeletons.size() == 4);
  ScratchDir dir;
  std::filesystem::copy_file(kClips + "tiny.amc", dir.path("TINY.AMC"));
  CHECK_THAT(format_error_message([&] { read_mocap_clip(dir.path("TINY.AMC"), o); }),
             Catch::Contains("TINY.AMC: no .asf skeleton beside the .amc"));
  o.asf = kClips + "tiny.asf";
  CHECK(read_mocap_clip(dir.path("TINY.AMC"), o).skeletons.size() == 5);
  o.asf.clear();
  std::filesystem::copy_file(kClips + "tiny.asf", dir.path("a.asf"));
  CHECK(read_mocap_clip(dir.path("TINY.AMC"), o).skeletons.size() == 5);
  std::filesystem::copy_file(kClips + "tiny.asf", dir.path("b.asf"));
  CHECK_THAT(format_error_message([&] { read_mocap_clip(dir.path("TINY.AMC"), o); }),
             Catch::Contains("several .asf skeletons"));
  test::write_file(dir.path("clip.c3d"), "");
  CHECK_THAT(format_error_message([&] { read_mocap_clip(dir.path("clip.c3d"), o); }),
             Catch::Contains("clip.c3d: unknown mocap clip extension '.c3d'"));
  o.joint_map.assign(kJointCount, "x");
  CHECK_THAT(format_error_message([&] { read_mocap_clip(kClips + "tiny.v3d", o); }),
             Catch::Contains("a joint map applies to BVH clips only"));
}

TEST_CASE("mocap clip: every shared clip is an upright subject facing the camera at 3 m",
          "[formats][posture][data]") {
  const std::string root = std::string(MORPHKIT_SHARED_DATA_DIR) + "/mocap/";
  if (!std::filesystem::is_directory(root)) {
    WARN("skipped: " << root << " is absent (../shared/data not available)");
    return;
  }
  std::vector<std::string> clips;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".bvh" || ext == ".amc" || ext == ".v3d") clips.push_back(e.path().string());
  }
  std::sort(clips.begin(), clips.end());
  CHECK(clips.size() >= 4);
  for (const std::string& c : clips) check_plausible(c.substr(root.size()), read_mocap_clip(c));
}
