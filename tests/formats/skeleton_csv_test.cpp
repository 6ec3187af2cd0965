// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/skeleton_csv.h"

#include <sstream>

#include "core/posture/random.h"
#include "formats/format_test_support.h"

using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

namespace {

SkeletonSequence sample(bool states, std::uint64_t seed) {
  Random r(seed);
  SkeletonSequence s;
  for (int i = 0; i < 4; ++i) {
    s.frames.push_back(10 + i);
    s.times.push_back(i / 30.0);
    Skeleton k;
    for (int j = 0; j < kJointCount; ++j)
      for (int c = 0; c < 3; ++c) k(j, c) = r.normal();
    s.skeletons.push_back(k);
    if (states) s.states.push_back(JointStates::Constant(i % 3));
  }
  return s;
}

std::string csv(const SkeletonSequence& s) {
  std::ostringstream o;
  write_skeleton_csv(o, s);
  return o.str();
}

std::string read_error(const std::string& text) {
  ScratchDir dir;
  const std::string p = dir.path("s.csv");
  test::write_file(p, text);
  return format_error_message([&] { read_skeleton_csv(p); });
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  return s.replace(s.find(from), from.size(), to);
}

}  // namespace

TEST_CASE("skeleton csv: write then read is exact, with and without states", "[formats][posture]") {
  ScratchDir dir;
  for (bool states : {false, true}) {
    const SkeletonSequence s = sample(states, states ? 2 : 1);
    const std::string text = csv(s);
    CHECK(text.rfind("frame,time,HipCenter_x,HipCenter_y,HipCenter_z", 0) == 0);
    test::write_file(dir.path("a.csv"), text);
    const SkeletonSequence r = read_skeleton_csv(dir.path("a.csv"));
    CHECK(r.frames == s.frames);
    CHECK(r.times == s.times);
    CHECK(r.skeletons == s.skeletons);
    CHECK(r.states == s.states);
    CHECK(csv(r) == text);
  }
}

TEST_CASE("skeleton csv: one-line errors name the line and column", "[formats][posture]") {
  const std::string good = csv(sample(true, 3));
  CHECK_THAT(
      read_error(replace(good, "Head_x", "Neck_x")),
      Catch::Matches(".*s\\.csv: line 1: column [0-9]+ \\('Neck_x'\\): unknown joint 'Neck'"));
  CHECK_THAT(read_error(replace(good, "Head_y", "Head_x")),
             Catch::Contains("line 1: column 16 ('Head_x'): duplicated column"));
  CHECK_THAT(read_error(replace(good, ",Spine_state", "")),
             Catch::Contains("line 1: missing column 'Spine_state'"));
  const std::size_t end2 = good.find('\n', good.find('\n') + 1);
  const std::size_t last = good.rfind(',', end2);
  CHECK_THAT(read_error(good.substr(0, last) + good.substr(end2)),
             Catch::Contains("line 2: expected 82 fields, got 81"));
  CHECK_THAT(read_error(replace(good, "Head_x", "Head_w")), Catch::Contains("unknown column"));
  CHECK_THAT(read_error(replace(good, "frame,time", "time,frame")),
             Catch::Contains("must start with 'frame,time'"));
  std::string missing = good.substr(0, good.find('\n'));
  missing = replace(missing, ",FootRight_state", "") + "\n";
  CHECK_THAT(read_error(missing), Catch::Contains("missing column 'FootRight_state'"));
  // Row 2, second field: the time.
  std::string text = good;
  const std::size_t row2 = text.find('\n') + 1, comma = text.find(',', row2);
  CHECK_THAT(read_error(text.substr(0, comma + 1) + "nan" + text.substr(text.find(',', comma + 1))),
             Catch::Contains("line 2: column 2 (time): not a finite number: 'nan'"));
  const std::size_t row3 = text.find('\n', row2) + 1;
  const std::string t1 = text.substr(comma + 1, text.find(',', comma + 1) - comma - 1);
  std::string repeated = text.substr(row3);
  repeated = text.substr(0, row3) + repeated.substr(0, repeated.find(',') + 1) + t1 +
             repeated.substr(repeated.find(',', repeated.find(',') + 1));
  CHECK_THAT(read_error(repeated), Catch::Contains("line 3: column 2 (time): time"));
  CHECK_THAT(read_error(good.substr(0, good.find('\n') + 1)), Catch::Contains("no frames"));
  CHECK_THAT(read_error(""), Catch::Contains("empty file"));
}
