// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/joint_rows.h"

#include <catch2/catch.hpp>
#include <random>

#include "formats/format_number.h"
#include "formats/format_test_support.h"
#include "formats/skeleton_csv_stream.h"

using namespace morphkit;
using Catch::Contains;
using test::format_error_message;

namespace {

// A two-joint tracker: its joint 1 ("Top") is the Kinect Head, joint 0 ("Base") every other
// Kinect joint; millimetres, x negated, confidence 0 not tracked and 1 tracked.
JointRowsLayout two_joints() {
  JointRowsLayout l;
  l.tracker = "Toy";
  l.joints = {"Base", "Top"};
  l.map.fill(0);
  l.map[3] = 1;
  l.scale = 0.001;
  l.axis_sign = {-1, 1, 1};
  l.state_of_confidence = {0, 2};
  return l;
}

SkeletonSequence read_text(const test::ScratchDir& dir, const std::string& text,
                           const JointRowsLayout& layout = two_joints()) {
  test::write_file(dir.path("rows.txt"), text);
  return read_joint_rows(dir.path("rows.txt"), layout);
}

std::string error_of(const std::string& text) {
  test::ScratchDir dir;
  return format_error_message([&] { read_text(dir, text); });
}

}  // namespace

TEST_CASE("joint rows: a header, comments, blank lines and mixed separators",
          "[formats][posture]") {
  test::ScratchDir dir;
  const SkeletonSequence s = read_text(dir,
                                       "time Base_x Base_y Base_z Base_c Top_x Top_y Top_z Top_c\n"
                                       "# a comment\n"
                                       "\n"
                                       "0.5, 100, 200, 3000, 1, -50, 700, 2500, 0\r\n"
                                       "0.75\t1000 0 0 0,,0 0 0 1\n");
  REQUIRE(s.skeletons.size() == 2);
  CHECK(s.frames == std::vector<long long>{0, 1});
  CHECK(s.times == std::vector<double>{0.5, 0.75});
  const Skeleton& a = s.skeletons[0];
  CHECK(a(0, 0) == Approx(-0.1));  // Base, x negated, millimetres to metres
  CHECK(a(0, 1) == Approx(0.2));
  CHECK(a(0, 2) == Approx(3.0));
  CHECK(a(3, 0) == Approx(0.05));  // Head is Top
  CHECK(a(3, 1) == Approx(0.7));
  CHECK(a(19, 2) == Approx(3.0));  // FootRight is Base
  CHECK(s.states[0][0] == 2);
  CHECK(s.states[0][3] == 0);
  CHECK(s.states[1][0] == 0);
  CHECK(s.states[1][3] == 2);
  CHECK(s.skeletons[1](4, 0) == Approx(-1.0));
}

TEST_CASE("joint rows: random values read back exactly with unit scale", "[formats][posture]") {
  JointRowsLayout layout = two_joints();
  layout.scale = 1;
  layout.axis_sign = {1, -1, 1};
  layout.state_of_confidence = {0, 1, 2};
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-5, 5);
  std::uniform_int_distribution<int> confidence(0, 2);
  std::string text;
  std::vector<std::array<double, 9>> rows;
  for (int r = 0; r < 50; ++r) {
    std::array<double, 9> row{};
    row[0] = 0.1 * r + u(rng) * 1e-3;
    for (int c = 1; c < 9; ++c) row[c] = c % 4 == 0 ? confidence(rng) : u(rng);
    rows.push_back(row);
    for (int c = 0; c < 9; ++c) text += (c ? "," : "") + format_number(row[c]);
    text += "\n";
  }
  test::ScratchDir dir;
  const SkeletonSequence s = read_text(dir, text, layout);
  REQUIRE(s.skeletons.size() == rows.size());
  bool exact = true;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    exact &= s.times[r] == rows[r][0];
    for (int k = 0; k < kJointCount; ++k) {
      const int c = k == 3 ? 5 : 1;
      exact &= s.skeletons[r](k, 0) == rows[r][c] && s.skeletons[r](k, 1) == -rows[r][c + 1] &&
               s.skeletons[r](k, 2) == rows[r][c + 2];
      exact &= s.states[r][k] == static_cast<int>(rows[r][c + 3]);
    }
  }
  CHECK(exact);
}

TEST_CASE("joint rows: one-line errors name the line, column and joint", "[formats][posture]") {
  const std::string row = "0 1 2 3 1 4 5 6 0\n";
  CHECK_THAT(error_of(row + "0.1 1 2 3 1 4 5 6\n"),
             Contains("rows.txt: line 2: expected 9 fields (time and 2 joints of x y z "
                      "confidence), got 8"));
  CHECK_THAT(error_of(row + "0.1 1 x 3 1 4 5 6 0\n"),
             Contains("rows.txt: line 2: column 3 (Base_y): not a finite number: 'x'"));
  CHECK_THAT(error_of(row + "0.1 1 2 3 1 4 5 inf 0\n"),
             Contains("line 2: column 8 (Top_z): not a finite number: 'inf'"));
  CHECK_THAT(error_of(row + "0.1 1 2 3 2 4 5 6 0\n"),
             Contains("line 2: column 5 (Base_confidence): confidence 2 is not one of 0..1"));
  CHECK_THAT(error_of(row + "0.1 1 2 3 0.5 4 5 6 0\n"),
             Contains("column 5 (Base_confidence): confidence 0.5 is not one of 0..1"));
  CHECK_THAT(error_of(row + "0.1 1 2 3 1 4 5 6 -1\n"),
             Contains("column 9 (Top_confidence): confidence -1 is not one of 0..1"));
  CHECK_THAT(error_of(row + "0 1 2 3 1 4 5 6 0\n"),
             Contains("line 2: column 1 (time): time 0 is not after the previous row's 0"));
  CHECK_THAT(error_of(row + "-0.5 1 2 3 1 4 5 6 0\n"),
             Contains("column 1 (time): time -0.5 is not after the previous row's 0"));
  // Only the first line may be a header.
  CHECK_THAT(error_of(row + "time x\n"), Contains("line 2: expected 9 fields"));
  CHECK_THAT(error_of(row + "t 1 2 3 1 4 5 6 0\n"),
             Contains("line 2: column 1 (time): not a finite number: 't'"));
  CHECK_THAT(error_of(""), Contains("rows.txt: no rows"));
  CHECK_THAT(error_of("time Base_x\n# nothing else\n\n"), Contains("rows.txt: no rows"));
  CHECK_THAT(error_of(row + std::string(kMaxSkeletonCsvLineBytes + 1, ' ') + "\n"),
             Contains("rows.txt: line 2: longer than 64 KiB (limit)"));
  CHECK_THAT(format_error_message([] { read_joint_rows("/nonexistent/rows.txt", two_joints()); }),
             Contains("/nonexistent/rows.txt: cannot open"));
}

TEST_CASE("joint rows: a line of exactly the limit is read", "[formats][posture]") {
  const std::string row = "0 1 2 3 1 4 5 6 0";
  test::ScratchDir dir;
  const SkeletonSequence s =
      read_text(dir, row + std::string(kMaxSkeletonCsvLineBytes - row.size(), ' ') + "\n");
  CHECK(s.skeletons.size() == 1);
}
