// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/scale_body.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/posture/procedural_motion.h"

using namespace morphkit;

TEST_CASE("scale body: bone lengths scaled per limb, directions and feet kept", "[posture]") {
  ProceduralMotionOptions m;
  m.kind = "walk";
  m.seconds = 2;
  const std::vector<Skeleton> frames = procedural_motion(m);
  BodyScale s;
  s.overall = 1.15;
  s.arms = 0.9;
  s.legs = 1.1;
  const std::vector<Skeleton> scaled = scale_body(frames, s);
  REQUIRE(scaled.size() == frames.size());
  for (std::size_t f = 0; f < frames.size(); f += 7) {
    const BoneLengths a = bone_lengths(frames[f]), b = bone_lengths(scaled[f]);
    for (int j = 1; j < kJointCount; ++j) {
      const bool arm = (j >= 5 && j <= 7) || (j >= 9 && j <= 11);
      const bool leg = (j >= 13 && j <= 15) || j >= 17;
      const double want = 1.15 * (arm ? 0.9 : 1.0) * (leg ? 1.1 : 1.0);
      CHECK(b[j] / a[j] == Approx(want).epsilon(1e-12));
      const int p = kJointParent[j];
      const Eigen::RowVector3d u = (frames[f].row(j) - frames[f].row(p)).normalized();
      const Eigen::RowVector3d v = (scaled[f].row(j) - scaled[f].row(p)).normalized();
      CHECK((u - v).norm() < 1e-12);
    }
    CHECK(scaled[f](0, 0) == Approx(frames[f](0, 0)));
    CHECK(scaled[f](0, 2) == Approx(frames[f](0, 2)));
  }
  const auto foot = [](const Skeleton& k) { return std::min(k(15, 1), k(19, 1)); };
  CHECK(foot(scaled[0]) == Approx(foot(frames[0])).margin(1e-12));
  const std::vector<Skeleton> same = scale_body(frames, {});
  CHECK((same[5] - frames[5]).norm() < 1e-12);
}

TEST_CASE("scale body: bad factors", "[posture]") {
  BodyScale s;
  s.arms = 0;
  CHECK_THROWS_AS(scale_body({}, s), InvalidInput);
}
