// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/msr_action3d_skeletons.h"

#include <catch2/catch.hpp>

#include "formats/format_test_support.h"
#include "formats/skeleton_csv_stream.h"

using Catch::Detail::Approx;
using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

namespace {

// `frames` frames; MSR joint m (1-based line in its frame) at (m, 1, 2) with confidence 1,
// except m = 4 (0.2) and m = 18 (0).
std::string msr_text(int frames) {
  std::string text;
  for (int f = 0; f < frames; ++f) {
    for (int m = 1; m <= 20; ++m) {
      text += std::to_string(m) + " 1 2 " + (m == 4 ? "0.2" : m == 18 ? "0" : "1") + "\n";
    }
  }
  return text;
}

}  // namespace

TEST_CASE("msr action3d: MSR joint order onto the Kinect SDK order, confidence to states",
          "[formats][posture]") {
  ScratchDir dir;
  test::write_file(dir.path("a_skeleton3D.txt"), msr_text(2));
  const SkeletonSequence s = read_msr_action3d_skeletons(dir.path("a_skeleton3D.txt"));
  REQUIRE(s.skeletons.size() == 2);
  CHECK(s.frames == std::vector<long long>{0, 1});
  CHECK(s.times[1] == Approx(1 / 15.0));
  const int msr_of_kinect[] = {7,  4,  3, 20, 1,  8,  10, 12, 2,  9,
                               11, 13, 5, 14, 16, 18, 6,  15, 17, 19};
  for (int k = 0; k < kJointCount; ++k) {
    CHECK(s.skeletons[0](k, 0) == msr_of_kinect[k]);
    CHECK(s.skeletons[1].row(k) == Eigen::RowVector3d(msr_of_kinect[k], 1, 2));
  }
  CHECK(s.states[0][1] == 1);   // Spine, confidence 0.2
  CHECK(s.states[0][15] == 1);  // FootLeft, confidence 0
  CHECK(s.states[0][0] == 2);
}

TEST_CASE("msr action3d: the rate sets the times; 0.5 is tracked, (0, 0, 0) not tracked",
          "[formats][posture]") {
  ScratchDir dir;
  std::string text = msr_text(3);
  text.replace(text.find("4 1 2 0.2"), 9, "0 0 0 1.0");  // MSR 4 = Spine at the origin
  text.replace(text.find("7 1 2 1"), 7, "7 1 2 0.5");    // MSR 7 = HipCenter
  test::write_file(dir.path("b.txt"), "\n" + text + "\n\n");
  const SkeletonSequence s = read_msr_action3d_skeletons(dir.path("b.txt"), 30);
  REQUIRE(s.skeletons.size() == 3);
  CHECK(s.times == std::vector<double>{0, 1 / 30.0, 2 / 30.0});
  CHECK(s.states[0][1] == 0);
  CHECK(s.states[0][0] == 2);
  CHECK(s.states[1][1] == 1);  // the later frames keep confidence 0.2
}

TEST_CASE("msr action3d: one-line errors name the line and column", "[formats][posture]") {
  ScratchDir dir;
  const auto error_of = [&](const std::string& t) {
    test::write_file(dir.path("bad.txt"), t);
    return format_error_message([&] { read_msr_action3d_skeletons(dir.path("bad.txt")); });
  };
  CHECK_THAT(error_of("1 2 3\n"),
             Catch::Contains("bad.txt: line 1: expected 4 fields (x y z confidence), got 3"));
  CHECK_THAT(error_of("1 2 3 1 5\n"), Catch::Contains("line 1: expected 4 fields"));
  CHECK_THAT(error_of("1 2 3 1\n1 x 3 1\n"),
             Catch::Contains("bad.txt: line 2: column 2 (y): not a finite number: 'x'"));
  CHECK_THAT(error_of("1 2 nan 1\n"),
             Catch::Contains("line 1: column 3 (z): not a finite number: 'nan'"));
  CHECK_THAT(error_of("1 2 3 1.5\n"),
             Catch::Contains("line 1: column 4 (confidence): 1.5 is not in [0, 1]"));
  CHECK_THAT(error_of("1 2 3 -0.25\n"),
             Catch::Contains("line 1: column 4 (confidence): -0.25 is not in [0, 1]"));
  CHECK_THAT(error_of(msr_text(2) + "1 2 3 1\n"),
             Catch::Contains("line 41: the last frame has 1 of its 20 joint lines"));
  CHECK_THAT(error_of(msr_text(1) + "\n1 2 3 1\n\n"),
             Catch::Contains("line 22: the last frame has 1 of its 20 joint lines"));
  CHECK_THAT(error_of(""), Catch::Contains("bad.txt: no joint lines"));
  CHECK_THAT(error_of("\n  \n"), Catch::Contains("bad.txt: no joint lines"));
  CHECK_THAT(error_of(std::string(kMaxSkeletonCsvLineBytes + 1, ' ')),
             Catch::Contains("bad.txt: line 1: longer than 64 KiB (limit)"));
  CHECK_THAT(format_error_message([] { read_msr_action3d_skeletons("/nonexistent/s.txt"); }),
             Catch::Contains("/nonexistent/s.txt: cannot open"));
}
