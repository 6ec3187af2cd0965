// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/subject_bone_lengths.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/posture/random.h"

using namespace morphkit;

namespace {

BoneLengths reference() {
  BoneLengths l;
  for (int j = 0; j < kJointCount; ++j) l[j] = 0.1 + 0.015 * j;
  l[0] = 0;
  return l;
}

// Frames of `truth` with a slow sinusoidal drift of relative std `drift` per bone (independent
// phases), as a Kinect reports them.
SubjectBoneLengths observe(const BoneLengths& truth, double drift, int frames) {
  SubjectBoneLengths s(reference());
  Random r(11);
  BoneLengths phase, freq;
  for (int j = 0; j < kJointCount; ++j)
    phase[j] = r.uniform(0, 6.28), freq[j] = r.uniform(0.05, 0.4);
  const Eigen::Matrix<bool, kJointCount, 1> tracked = Eigen::Matrix<bool, kJointCount, 1>::Ones();
  for (int f = 0; f < frames; ++f) {
    BoneLengths l = truth;
    for (int j = 1; j < kJointCount; ++j)
      l[j] *= 1 + std::sqrt(2.0) * drift * std::sin(6.283 * freq[j] * f / 30 + phase[j]);
    s.add(l, tracked);
  }
  return s;
}

double worst_relative(const BoneLengths& a, const BoneLengths& b) {
  return (a - b)
      .tail<kJointCount - 1>()
      .cwiseQuotient(b.tail<kJointCount - 1>())
      .cwiseAbs()
      .maxCoeff();
}

}  // namespace

TEST_CASE("subject bone lengths: the reference body keeps its lengths under drift", "[posture]") {
  for (int frames : {5, 60, 300, 900}) {
    const SubjectBoneLengths s = observe(reference(), 0.125, frames);
    INFO(frames << " frames");
    // Five frames barely tell the size: within 2 %; later within 1 %.
    CHECK(worst_relative(s.estimate(), reference()) < (frames <= 5 ? 0.02 : 0.01));
  }
}

TEST_CASE("subject bone lengths: another body's proportions are found", "[posture]") {
  BoneLengths truth = reference();
  // Wider shoulders and hips, shorter spine: another mocap source's joint placement.
  truth[4] *= 1.5, truth[8] *= 1.5, truth[12] *= 1.7, truth[16] *= 1.7, truth[1] *= 0.7;
  truth *= 1.1;
  const SubjectBoneLengths noiseless = observe(truth, 0.0, 120);
  CHECK(worst_relative(noiseless.estimate(), truth) < 0.06);
  const SubjectBoneLengths drifting = observe(truth, 0.125, 600);
  CHECK(worst_relative(drifting.estimate(), truth) < 0.12);
  // Much closer than the reference.
  CHECK(worst_relative(drifting.estimate(), truth) < 0.3 * worst_relative(reference(), truth));
}

TEST_CASE("subject bone lengths: nothing seen, untracked bones and bad input", "[posture]") {
  SubjectBoneLengths s(reference());
  CHECK(s.estimate() == reference());
  CHECK(s.scale() == 1);
  s.add(2 * reference(), Eigen::Matrix<bool, kJointCount, 1>::Zero());
  CHECK(s.estimate() == reference());
  BoneLengths bad = reference();
  bad[3] = 0;
  CHECK_THROWS_AS(SubjectBoneLengths(bad), InvalidInput);
  CHECK_THROWS_AS(SubjectBoneLengths(reference(), 0.5), InvalidInput);
}
