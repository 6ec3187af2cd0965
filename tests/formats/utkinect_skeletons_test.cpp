// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/utkinect_skeletons.h"

#include <catch2/catch.hpp>
#include <fstream>

#include "formats/format_test_support.h"

using Catch::Detail::Approx;
using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

namespace {

// 20 joints of " 0.1 0.2 3".
std::string joints() {
  std::string text;
  for (int j = 0; j < kJointCount; ++j) text += " 0.1 0.2 3";
  return text;
}

UtkinectOptions increasing() {
  UtkinectOptions o;
  o.increasing = true;
  return o;
}

}  // namespace

TEST_CASE("utkinect: frame numbers, times frame / rate, joints in SDK order",
          "[formats][posture]") {
  ScratchDir dir;
  std::string line = "7";
  for (int j = 0; j < kJointCount; ++j) {
    line += " " + std::to_string(j) + " " + std::to_string(-j) + " 2.5";
  }
  test::write_file(dir.path("j.txt"), "\n" + line + "\n  \n");
  const SkeletonSequence s = read_utkinect_skeletons(dir.path("j.txt"));
  REQUIRE(s.skeletons.size() == 1);
  CHECK(s.frames == std::vector<long long>{7});
  CHECK(s.times[0] == 7 / 30.0);
  CHECK(s.states.empty());
  for (int j = 0; j < kJointCount; ++j) {
    CHECK(s.skeletons[0].row(j) == Eigen::RowVector3d(j, -j, 2.5));
  }
  UtkinectOptions o;
  o.rate = 10;
  CHECK(read_utkinect_skeletons(dir.path("j.txt"), o).times[0] == 0.7);
}

TEST_CASE("utkinect: increasing keeps the first of repeated frames, gaps keep their times",
          "[formats][posture]") {
  ScratchDir dir;
  const std::string j = joints();
  test::write_file(dir.path("j.txt"), "10" + j + "\n12" + j + "\n12" +
                                          std::string(j).replace(1, 3, "9.9") + "\n15" + j + "\n");
  const SkeletonSequence s = read_utkinect_skeletons(dir.path("j.txt"), increasing());
  REQUIRE(s.frames == std::vector<long long>{10, 12, 15});
  CHECK(s.times[2] == Approx(0.5));
  CHECK(s.skeletons[1](0, 0) == Approx(0.1));  // the first line of frame 12
  CHECK(s.states.empty());
  // Without `increasing` (posture-sim --calibrate) every line is kept, as written.
  const SkeletonSequence all = read_utkinect_skeletons(dir.path("j.txt"));
  CHECK(all.frames == std::vector<long long>{10, 12, 12, 15});
  CHECK(all.skeletons[2](0, 0) == Approx(9.9));
  test::write_file(dir.path("back.txt"), "10" + j + "\n9" + j + "\n");
  CHECK(read_utkinect_skeletons(dir.path("back.txt")).frames == std::vector<long long>{10, 9});
  CHECK_THAT(
      format_error_message([&] { read_utkinect_skeletons(dir.path("back.txt"), increasing()); }),
      Catch::Contains("back.txt: line 2: column 1: frame 9 is below the previous 10"));
}

TEST_CASE("utkinect: one-line errors name the line and column", "[formats][posture]") {
  ScratchDir dir;
  const std::string j = joints();
  const auto error_of = [&](const std::string& text) {
    test::write_file(dir.path("bad.txt"), text);
    return format_error_message([&] { read_utkinect_skeletons(dir.path("bad.txt")); });
  };
  CHECK_THAT(error_of("10" + j + " \n11" + std::string(j).replace(1, 3, "nan") + "\n"),
             Catch::Contains("bad.txt: line 2: column 2: not a finite number: 'nan'"));
  CHECK_THAT(error_of("10" + j + " 4\n"),
             Catch::Contains("bad.txt: line 1: expected 61 fields, got 62"));
  CHECK_THAT(error_of("10" + j.substr(0, j.size() - 2) + "\n"),
             Catch::Contains("line 1: expected 61 fields, got 60"));
  CHECK_THAT(error_of("x" + j + "\n"),
             Catch::Contains("line 1: column 1: not a finite number: 'x'"));
  CHECK_THAT(error_of(""), Catch::Contains("bad.txt: no skeleton lines"));
  CHECK_THAT(error_of("\n\n"), Catch::Contains("bad.txt: no skeleton lines"));
  CHECK_THAT(format_error_message([] { read_utkinect_skeletons("/nonexistent/j.txt"); }),
             Catch::Contains("/nonexistent/j.txt: cannot open"));
}

TEST_CASE("utkinect: the real files read as 20-joint skeletons", "[formats][posture][data]") {
  const std::string file =
      std::string(MORPHKIT_SHARED_DATA_DIR) + "/kinect/utkinect/joints_s01_e01.txt";
  if (!std::ifstream(file)) {
    WARN("skipped: " << file << " is absent (../shared/data not available)");
    return;
  }
  const SkeletonSequence s = read_utkinect_skeletons(file);
  CHECK(s.skeletons.size() > 100);
  CHECK(s.frames.front() == 190);
  // Plausible human: the head above the hips, a few metres in front of the camera.
  CHECK(s.skeletons[0](3, 1) > s.skeletons[0](0, 1));
  CHECK(s.skeletons[0](0, 2) > 1);
  CHECK(s.skeletons[0](0, 0) == 0.807139);
}
