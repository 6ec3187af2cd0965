// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/fit_bone_lengths.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/posture/procedural_motion.h"
#include "core/posture/random.h"
#include "core/posture/retarget.h"

using namespace morphkit;

TEST_CASE("fit bone lengths: reaches the lengths, moves joints less than a retarget", "[posture]") {
  ProceduralMotionOptions m;
  m.kind = "wave";
  m.seconds = 2;
  const std::vector<Skeleton> frames = procedural_motion(m);
  Random r(5);
  double fitted_moved = 0, retarget_moved = 0;
  for (std::size_t f = 0; f < frames.size(); f += 5) {
    const Skeleton& truth = frames[f];
    Skeleton noisy = truth;
    for (int j = 0; j < kJointCount; ++j)
      for (int c = 0; c < 3; ++c) noisy(j, c) += 0.02 * r.normal();
    const BoneLengths target = bone_lengths(truth);
    const Skeleton fitted = fit_bone_lengths(noisy, target);
    const BoneLengths got = bone_lengths(fitted);
    for (int j = 1; j < kJointCount; ++j) CHECK(got[j] == Approx(target[j]).epsilon(2e-3));
    fitted_moved += (fitted - noisy).rowwise().norm().mean();
    retarget_moved += (retarget(noisy, target) - noisy).rowwise().norm().mean();
    // Nearer the truth than the noisy input.
    CHECK((fitted - truth).rowwise().norm().mean() < (noisy - truth).rowwise().norm().mean());
  }
  CHECK(fitted_moved < 0.7 * retarget_moved);
  // A skeleton that already has the lengths stays where it is.
  CHECK((fit_bone_lengths(frames[0], bone_lengths(frames[0])) - frames[0]).norm() < 1e-12);
}

TEST_CASE("fit bone lengths: symmetric lengths and bad input", "[posture]") {
  BoneLengths l;
  for (int j = 0; j < kJointCount; ++j) l[j] = 0.1 + 0.01 * j;
  const BoneLengths s = symmetric_bone_lengths(l);
  CHECK(s[5] == s[9]);
  CHECK(s[5] == Approx(0.5 * (l[5] + l[9])));
  CHECK(s[13] == s[17]);
  CHECK(s[1] == l[1]);
  CHECK(s[3] == l[3]);
  BoneLengths bad = l;
  bad[4] = 0;
  CHECK_THROWS_AS(fit_bone_lengths(Skeleton::Zero(), bad), InvalidInput);
  CHECK_THROWS_AS(fit_bone_lengths(Skeleton::Zero(), l, 0), InvalidInput);
}
