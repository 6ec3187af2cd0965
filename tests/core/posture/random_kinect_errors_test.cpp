// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/random_kinect_errors.h"

#include <catch2/catch.hpp>

#include "core/errors.h"

using namespace morphkit;

TEST_CASE("random kinect errors: inside the ranges, deterministic, different per seed",
          "[posture]") {
  const KinectErrorRanges r;
  int confused = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const KinectSimulatorOptions o = random_kinect_errors(seed, r);
    CHECK(o.jitter >= r.jitter[0]);
    CHECK(o.jitter <= r.jitter[1]);
    CHECK(o.bone_drift >= r.bone_drift[0]);
    CHECK(o.bone_drift <= r.bone_drift[1]);
    CHECK(o.surface_bias >= r.surface_bias[0]);
    CHECK(o.surface_bias <= r.surface_bias[1]);
    CHECK(o.occlusion_bias >= r.occlusion_bias[0]);
    CHECK(o.occlusion_bias <= r.occlusion_bias[1]);
    CHECK(o.inferred_jitter >= r.inferred_jitter[0]);
    CHECK(o.inferred_jitter <= r.inferred_jitter[1]);
    CHECK(o.seed == seed);
    confused += o.left_right_confusion;
    const KinectSimulatorOptions again = random_kinect_errors(seed, r);
    CHECK(again.jitter == o.jitter);
    CHECK(again.surface_bias == o.surface_bias);
  }
  // 0.8 of 200 draws, within a wide margin.
  CHECK(confused > 130);
  CHECK(confused < 190);
  CHECK(random_kinect_errors(1, r).jitter != random_kinect_errors(2, r).jitter);
}

TEST_CASE("random kinect errors: bad ranges", "[posture]") {
  KinectErrorRanges r;
  r.jitter[0] = 0.01;
  r.jitter[1] = 0.001;
  CHECK_THROWS_AS(random_kinect_errors(1, r), InvalidInput);
  r = {};
  r.confusion_probability = 2;
  CHECK_THROWS_AS(random_kinect_errors(1, r), InvalidInput);
}
