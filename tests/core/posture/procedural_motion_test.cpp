// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/procedural_motion.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("procedural motion: frame count, camera-space placement, fixed bone lengths",
          "[posture]") {
  for (const char* kind : {"walk", "wave", "turn", "calibrate", "reach", "hide", "cross"}) {
    INFO(kind);
    ProceduralMotionOptions o;
    o.kind = kind;
    o.seconds = 4;
    o.rate = 15;
    const std::vector<Skeleton> m = procedural_motion(o);
    REQUIRE(m.size() == 60);
    const BoneLengths first = bone_lengths(m[0]);
    for (const Skeleton& s : m) {
      CHECK(s.allFinite());
      CHECK(s.col(2).minCoeff() > 1.5);  // in front of the camera
      CHECK(s.col(2).maxCoeff() < 4.0);
      CHECK(s.row(3).y() > s.row(0).y());  // head above the hips
      CHECK((bone_lengths(s) - first).cwiseAbs().maxCoeff() < 1e-9);
    }
  }
}

TEST_CASE("procedural motion: deterministic per seed, scaled by height", "[posture]") {
  ProceduralMotionOptions o;
  o.seconds = 1;
  const std::vector<Skeleton> a = procedural_motion(o), b = procedural_motion(o);
  for (std::size_t t = 0; t < a.size(); ++t) CHECK(a[t] == b[t]);
  o.seed = 2;
  CHECK(procedural_motion(o)[5] != a[5]);
  o.seed = 1;
  o.height = 3.5;
  const std::vector<Skeleton> tall = procedural_motion(o);
  CHECK(bone_lengths(tall[0]).tail(kJointCount - 1).sum() ==
        Approx(2 * bone_lengths(a[0]).tail(kJointCount - 1).sum()).epsilon(1e-12));
}

TEST_CASE("procedural motion: a calibration pose holds still, a turn faces away half the time",
          "[posture]") {
  ProceduralMotionOptions o;
  o.kind = "calibrate";
  o.seconds = 2;
  const std::vector<Skeleton> still = procedural_motion(o);
  double moved = 0;
  for (const Skeleton& s : still)
    moved = std::max(moved, (s - still[0]).rowwise().norm().maxCoeff());
  CHECK(moved < 0.1);
  o.kind = "turn";
  o.seconds = 10;
  int away = 0;
  const std::vector<Skeleton> turn = procedural_motion(o);
  for (const Skeleton& s : turn) away += ((s.row(8) - s.row(4)) + (s.row(16) - s.row(12))).x() < 0;
  CHECK(std::abs(away - static_cast<int>(turn.size()) / 2) < static_cast<int>(turn.size()) / 10);
}

TEST_CASE("procedural motion: unknown kinds and non-positive options throw", "[posture]") {
  ProceduralMotionOptions o;
  o.kind = "dance";
  CHECK_THROWS_AS(procedural_motion(o), InvalidInput);
  o.kind = "walk";
  o.seconds = 0;
  CHECK_THROWS_AS(procedural_motion(o), InvalidInput);
  o.seconds = 1;
  o.rate = -30;
  CHECK_THROWS_AS(procedural_motion(o), InvalidInput);
  o.rate = 30;
  o.height = 0;
  CHECK_THROWS_AS(procedural_motion(o), InvalidInput);
}
