// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/skeleton_plausibility.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/posture/kinect_simulator.h"
#include "core/posture/procedural_motion.h"

using namespace morphkit;

TEST_CASE("skeleton plausibility: a rigid symmetric body at rest is perfect", "[posture]") {
  ProceduralMotionOptions m;
  m.kind = "calibrate";
  m.seconds = 1;
  const std::vector<Skeleton> still(20, procedural_motion(m)[0]);
  const SkeletonPlausibility p = skeleton_plausibility(still, &still);
  CHECK(p.frames == 20);
  CHECK(p.mean_bone_variation < 1e-12);
  CHECK(p.mean_asymmetry < 1e-9);
  CHECK(p.jitter == 0);
  CHECK(p.displacement == 0);
}

TEST_CASE("skeleton plausibility: known figures on hand-made frames", "[posture]") {
  Skeleton a = Skeleton::Zero();
  for (int j = 1; j < kJointCount; ++j)
    a.row(j) = a.row(kJointParent[j]) + Eigen::RowVector3d(0, 0.1, 0);
  Skeleton b = a;
  // The left hand bone twice as long in every other frame: lengths 0.1 and 0.2, CV 1/3.
  b.row(7) = b.row(6) + Eigen::RowVector3d(0, 0.2, 0);
  const std::vector<Skeleton> s = {a, b, a, b};
  const SkeletonPlausibility p = skeleton_plausibility(s, &s);
  CHECK(p.bone_variation[7] == Approx(1.0 / 3));
  CHECK(p.bone_variation[6] == Approx(0).margin(1e-12));
  // Hand pair: |0.1 - 0.1| = 0 in a, |0.2 - 0.1| / 0.15 in b.
  CHECK(p.asymmetry[3] == Approx((2.0 / 3) / 2));
  // The left hand alternates by 0.1 m: second difference 0.2 m on 1 of 20 joints.
  CHECK(p.jitter == Approx(0.2 / 20));
  const std::vector<Skeleton> raw = {a, a, a, a};
  CHECK(skeleton_plausibility(s, &raw).displacement == Approx(0.1 / 20 / 2));
}

TEST_CASE("skeleton plausibility: a simulated Kinect is less plausible than its mocap",
          "[posture]") {
  ProceduralMotionOptions m;
  m.kind = "walk";
  m.seconds = 4;
  const std::vector<Skeleton> truth = procedural_motion(m);
  const KinectSimulation k = simulate_kinect(truth);
  const SkeletonPlausibility t = skeleton_plausibility(truth),
                             r = skeleton_plausibility(k.skeletons);
  CHECK(r.mean_bone_variation > 5 * t.mean_bone_variation);
  CHECK(r.jitter > 2 * t.jitter);
}

TEST_CASE("skeleton plausibility: NaN joints are left out; bad input", "[posture]") {
  Skeleton a = Skeleton::Zero();
  for (int j = 1; j < kJointCount; ++j)
    a.row(j) = a.row(kJointParent[j]) + Eigen::RowVector3d(0.1, 0, 0);
  Skeleton b = a;
  b(7, 0) = std::nan("");
  const SkeletonPlausibility p = skeleton_plausibility({a, b, a});
  CHECK(std::isfinite(p.jitter));
  CHECK(std::isfinite(p.mean_bone_variation));
  CHECK_THROWS_AS(skeleton_plausibility({}), InvalidInput);
  const std::vector<Skeleton> one = {a};
  CHECK_THROWS_AS(skeleton_plausibility({a, a}, &one), InvalidInput);
}
