// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/v3d.h"

#include <cmath>

#include "formats/format_test_support.h"

using Catch::Detail::Approx;
using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

namespace {

const std::string kTiny = std::string(MORPHKIT_TESTDATA_DIR) + "/posture/clips/tiny.v3d";

// Line `line` (1-based) of tiny.v3d with tab-separated field `field` (0-based) set to `value`.
std::string tiny_with(int line, std::size_t field, const std::string& value) {
  std::istringstream in(test::read_file(kTiny));
  std::string out, l;
  for (int i = 1; std::getline(in, l); ++i) {
    if (i == line) {
      std::size_t start = 0;
      for (std::size_t f = 0; f < field; ++f) start = l.find('\t', start) + 1;
      const std::size_t end = l.find('\t', start);
      l.replace(start, end == std::string::npos ? std::string::npos : end - start, value);
    }
    out += l + "\n";
  }
  return out;
}

}  // namespace

TEST_CASE("v3d: the UMONS joints, z up, become Kinect joints facing the camera",
          "[formats][posture]") {
  V3dOptions o;
  o.source_rate = 30;
  const SkeletonSequence s = read_v3d_skeletons(kTiny, o);
  REQUIRE(s.skeletons.size() == 4);
  const Skeleton& a = s.skeletons[0];
  // Head: midpoint of FHead (1.72) and BHead (1.70); Pelvis 0.98 and the feet at 0.03.
  CHECK(a(3, 1) - a(0, 1) == Approx(1.71 - 0.98));
  CHECK(std::min(a(15, 1), a(19, 1)) == Approx(-1));
  CHECK(a(0, 0) == Approx(0).margin(1e-12));
  CHECK(a(0, 2) == Approx(3));
  // Facing +x in the file: turned to face the camera, the feet (ahead of the ankles) point to -z
  // and the subject's left (+y in the file) is at -x, as for BVH.
  CHECK(a(15, 2) < a(14, 2));
  CHECK(a(4, 0) == Approx(-0.18));
  CHECK(bone_lengths(a)[5] == Approx(std::hypot(0.04, 0.28)));  // LShoulder-LElbow
  // The left hand rises 2 cm per frame.
  CHECK(s.skeletons[3](7, 1) - a(7, 1) == Approx(0.06));
  // 179 Hz by default: 4 frames are 3 / 179 s, one Kinect frame.
  CHECK(read_v3d_skeletons(kTiny).skeletons.size() == 1);
}

TEST_CASE("v3d: malformed files are one-line errors naming the file and line",
          "[formats][posture]") {
  ScratchDir dir;
  const auto error_of = [&](const std::string& text) {
    test::write_file(dir.path("bad.v3d"), text);
    return format_error_message([&] { read_v3d_skeletons(dir.path("bad.v3d")); });
  };
  // Field 1 + 6 * 10 + 2 is LHand Z (the 11th joint).
  CHECK_THAT(error_of(tiny_with(7, 63, "high")),
             Catch::Matches(".*bad\\.v3d: line 7: column 64 \\(LHand Z\\): not a finite number: "
                            "'high'"));
  CHECK_THAT(error_of(tiny_with(8, 63, "nan")), Catch::Contains("line 8: column 64 (LHand Z)"));
  CHECK_THAT(error_of(tiny_with(6, 63, "0.84\t0")),
             Catch::Contains("bad.v3d: line 6: expected 127 fields, got 128"));
  // A joint the map needs is missing (renamed in the joint-name line 2).
  std::string renamed = test::read_file(kTiny);
  for (auto at = renamed.find("\tLHand"); at != std::string::npos; at = renamed.find("\tLHand"))
    renamed.replace(at, 6, "\tLPalm");
  CHECK_THAT(error_of(renamed), Catch::Contains("bad.v3d: line 2: no joint 'LHand'"));
  CHECK_THAT(error_of(tiny_with(5, 0, "FRAME")),
             Catch::Contains("bad.v3d: line 5: expected 'ITEM' in column 1"));
  CHECK_THAT(error_of("a\nb\n"), Catch::Contains("bad.v3d: line 3: expected 5 header lines"));
  std::string header_only;
  std::istringstream in(test::read_file(kTiny));
  for (std::string l; header_only.size() < 100000 && std::getline(in, l) && l.rfind("1\t", 0);)
    header_only += l + "\n";
  CHECK_THAT(error_of(header_only), Catch::Contains("bad.v3d: no frames"));
}

TEST_CASE("v3d: the shared UMONS tai chi clip", "[formats][posture][data]") {
  const std::string f = std::string(MORPHKIT_SHARED_DATA_DIR) + "/mocap/umons/taichi.v3d";
  if (!std::ifstream(f)) {
    WARN("skipped: " << f << " is absent (../shared/data not available)");
    return;
  }
  const SkeletonSequence s = read_v3d_skeletons(f);
  // 2,990 frames at 179 Hz: 16.7 s, 501 Kinect frames.
  CHECK(s.skeletons.size() == 501);
  CHECK(bone_lengths(s.skeletons[0])[13] > 0.3);
}
