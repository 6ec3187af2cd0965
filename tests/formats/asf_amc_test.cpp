// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/asf_amc.h"

#include <cmath>
#include <regex>

#include "formats/format_test_support.h"

using Catch::Detail::Approx;
using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

namespace {

const std::string kClips = std::string(MORPHKIT_TESTDATA_DIR) + "/posture/clips/";

// testdata/posture/clips/tiny.amc with `from` replaced by `to` (once).
std::string tiny_amc_with(const std::string& from, const std::string& to) {
  std::string amc = test::read_file(kClips + "tiny.amc");
  const auto at = amc.find(from);
  REQUIRE(at != std::string::npos);
  return amc.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("asf/amc: forward kinematics, units and placement of a hand-written skeleton",
          "[formats][posture]") {
  AsfAmcOptions o;
  o.source_rate = 30;  // the 5 frames are 5 Kinect frames
  const SkeletonSequence s = read_asf_amc_skeletons(kClips + "tiny.asf", kClips + "tiny.amc", o);
  REQUIRE(s.skeletons.size() == 5);
  CHECK(s.times[4] == Approx(4 / 30.0));
  const Skeleton& a = s.skeletons[0];
  // length 0.0254 makes one unit a metre: the bones are the ASF lengths.
  const BoneLengths l = bone_lengths(a);
  CHECK(l[1] == Approx(0.1));    // Spine: lowerback
  CHECK(l[2] == Approx(0.45));   // ShoulderCenter: upperback + lowerneck
  CHECK(l[3] == Approx(0.15));   // Head: the head bone
  CHECK(l[5] == Approx(0.3));    // ElbowLeft: humerus
  CHECK(l[7] == Approx(0.08));   // HandLeft: lwrist
  CHECK(l[13] == Approx(0.45));  // KneeLeft: femur
  CHECK(l[15] == Approx(0.15));  // FootLeft: lfoot
  // Placed: root at x = 0, z = 3, the feet on y = -1, the head above; facing the camera, so the
  // feet point to -z and the subject's left (+x in the ASF) is at -x.
  CHECK(a(0, 0) == Approx(0).margin(1e-12));
  CHECK(a(0, 2) == Approx(3));
  CHECK(std::min(a(15, 1), a(19, 1)) == Approx(-1));
  CHECK(a(3, 1) > a(0, 1));
  CHECK(a(15, 2) < a(14, 2));
  CHECK(a(12, 0) < a(16, 0));
  // The root walks 0.1 m per frame along ASF +z, toward the camera; the left knee and elbow bend.
  CHECK(s.skeletons[4](0, 2) == Approx(2.6));
  CHECK((s.skeletons[4].row(14) - a.row(14)).norm() > 0.05);
  CHECK((s.skeletons[4].row(7) - a.row(7)).norm() > 0.05);
  CHECK((s.skeletons[4].row(11) - a.row(11)).norm() == Approx(0.4));  // right hand: only walks
  // Scale and unit: 0.0254 / 0.45 m per unit for a CMU-like file, or the option.
  std::string asf = test::read_file(kClips + "tiny.asf");
  asf.replace(asf.find("  length 0.0254"), 15, "  length 0.45");
  ScratchDir dir;
  test::write_file(dir.path("cmu.asf"), asf);
  const SkeletonSequence c = read_asf_amc_skeletons(dir.path("cmu.asf"), kClips + "tiny.amc", o);
  CHECK(bone_lengths(c.skeletons[0])[13] == Approx(0.45 * 0.0254 / 0.45));
  o.scale = 2;
  const SkeletonSequence d = read_asf_amc_skeletons(kClips + "tiny.asf", kClips + "tiny.amc", o);
  CHECK(bone_lengths(d.skeletons[0])[13] == Approx(0.9));
}

TEST_CASE("asf/amc: 120 Hz motion is resampled to 30 Hz", "[formats][posture]") {
  ScratchDir dir;
  std::string amc = ":FULLY-SPECIFIED\n:DEGREES\n";
  for (int f = 1; f <= 9; ++f) {
    amc += std::to_string(f) + "\nroot 0 1 " + std::to_string(0.01 * (f - 1)) +
           " 0 0 0\nlowerback 0 0 0\nlfemur 0 0 0\nltibia 0\nrfemur 0 0 0\nrtibia 0\n"
           "lhumerus 0 0 0\nlradius 0\nrhumerus 0 0 0\nrradius 0\n";
  }
  test::write_file(dir.path("m.amc"), amc);
  const SkeletonSequence s = read_asf_amc_skeletons(kClips + "tiny.asf", dir.path("m.amc"));
  REQUIRE(s.skeletons.size() == 3);  // 8 / 120 s = 2 Kinect frame times
  CHECK(s.skeletons[1](0, 2) == Approx(3 - 0.04));
  CHECK(s.skeletons[2](0, 2) == Approx(3 - 0.08));
}

TEST_CASE("asf/amc: malformed files are one-line errors naming the file and line",
          "[formats][posture]") {
  ScratchDir dir;
  const auto error_of_amc = [&](const std::string& amc) {
    test::write_file(dir.path("bad.amc"), amc);
    return format_error_message(
        [&] { read_asf_amc_skeletons(kClips + "tiny.asf", dir.path("bad.amc")); });
  };
  CHECK_THAT(error_of_amc(tiny_amc_with("lfemur 0 0 0", "lfemur 0 x 0")),
             Catch::Matches(".*bad\\.amc: line 7: expected a number, got 'x'"));
  CHECK_THAT(error_of_amc(tiny_amc_with("lfemur 0 0 0", "lfemur 0 0")),
             Catch::Matches(".*bad\\.amc: line 7: bone 'lfemur' needs 3 values, got 2"));
  CHECK_THAT(error_of_amc(tiny_amc_with("lfemur 0 0 0", "lfemur 0 0 inf")),
             Catch::Contains("bad.amc: line 7: expected a number, got 'inf'"));
  CHECK_THAT(error_of_amc(tiny_amc_with("lfemur 0 0 0", "lfemur 0 0 0\nlfemur 0 0 0")),
             Catch::Contains("line 8: bone 'lfemur' given twice"));
  CHECK_THAT(error_of_amc(tiny_amc_with("lfemur 0 0 0", "ltail 1")),
             Catch::Contains("bad.amc: line 7: unknown bone 'ltail'"));
  CHECK_THAT(error_of_amc(tiny_amc_with("rtibia 0\n", "")),
             Catch::Contains("bad.amc: line 4: frame has no values for bone 'rtibia'"));
  CHECK_THAT(error_of_amc(":DEGREES\nroot 0 0 0 0 0 0\n"),
             Catch::Contains("line 2: bone values before the first frame number"));
  CHECK_THAT(error_of_amc(":DEGREES\n"), Catch::Contains("bad.amc: no frames"));

  // A bone the Kinect map needs is missing from the skeleton.
  std::string asf = test::read_file(kClips + "tiny.asf");
  asf.replace(asf.find("name lradius"), 12, "name lforearm");
  asf.replace(asf.find("lhumerus lradius"), 16, "lhumerus lforearm");
  asf.replace(asf.find("lradius lwrist"), 14, "lforearm lwrist");
  test::write_file(dir.path("missing.asf"), asf);
  CHECK_THAT(format_error_message(
                 [&] { read_asf_amc_skeletons(dir.path("missing.asf"), kClips + "tiny.amc"); }),
             Catch::Contains("missing.asf: no bone 'lradius' for WristLeft"));
  // Malformed ASF lines.
  std::string bad = test::read_file(kClips + "tiny.asf");
  bad.replace(bad.find("length 0.42"), 11, "length 0.4 2");
  test::write_file(dir.path("bad.asf"), bad);
  CHECK_THAT(format_error_message(
                 [&] { read_asf_amc_skeletons(dir.path("bad.asf"), kClips + "tiny.amc"); }),
             Catch::Matches(".*bad\\.asf: line [0-9]+: 'length' needs 1 values, got 2"));
  bad = test::read_file(kClips + "tiny.asf");
  bad.replace(bad.find("lfemur ltibia"), 13, "lfemur lshin");
  test::write_file(dir.path("bad.asf"), bad);
  CHECK_THAT(format_error_message(
                 [&] { read_asf_amc_skeletons(dir.path("bad.asf"), kClips + "tiny.amc"); }),
             Catch::Matches(".*bad\\.asf: line [0-9]+: hierarchy: unknown bone 'lshin'"));
}

TEST_CASE("asf/amc: the shared HDM05 clip", "[formats][posture][data]") {
  const std::string dir = std::string(MORPHKIT_SHARED_DATA_DIR) + "/mocap/hdm05/";
  if (!std::ifstream(dir + "HDM_dg.asf")) {
    WARN("skipped: " << dir << " is absent (../shared/data not available)");
    return;
  }
  const SkeletonSequence s =
      read_asf_amc_skeletons(dir + "HDM_dg.asf", dir + "HDM_dg_06-03_03_120.amc");
  // 6,063 lines of 30 values per frame at 120 Hz: 202 frames, 1.675 s, 51 Kinect frames.
  CHECK(s.skeletons.size() == 51);
  const BoneLengths l = bone_lengths(s.skeletons[0]);
  CHECK(l[13] == Approx(6.69088 * 0.0254 / 0.45));  // lfemur
  CHECK(l[5] == Approx(4.58161 * 0.0254 / 0.45));   // lhumerus
}
