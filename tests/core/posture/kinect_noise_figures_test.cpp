// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/kinect_noise_figures.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/posture/procedural_motion.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("kinect noise figures: a still or uniformly moving skeleton has none", "[posture]") {
  const Skeleton s = procedural_motion(ProceduralMotionOptions{"calibrate", 0.1})[0];
  std::vector<Skeleton> still(10, s), moving;
  for (int t = 0; t < 10; ++t) moving.push_back(s.rowwise() + Eigen::RowVector3d(0.25 * t, 0, 0));
  const KinectNoiseFigures f = kinect_noise_figures({still, moving});
  CHECK(f.sequences == 2);
  CHECK(f.frames == 20);
  CHECK(f.jitter < 1e-12);
  CHECK(f.bone_drift < 1e-12);
}

TEST_CASE("kinect noise figures: recover the std of white noise", "[posture]") {
  const Skeleton s = procedural_motion(ProceduralMotionOptions{"calibrate", 0.1})[0];
  Random r(71);
  for (double sigma : {0.001, 0.005}) {
    std::vector<std::vector<Skeleton>> sequences(3);
    for (auto& seq : sequences)
      for (int t = 0; t < 400; ++t) {
        Skeleton n = s;
        for (int j = 0; j < kJointCount; ++j)
          for (int c = 0; c < 3; ++c) n(j, c) += sigma * r.normal();
        seq.push_back(n);
      }
    const KinectNoiseFigures f = kinect_noise_figures(sequences);
    CHECK(f.jitter == Approx(sigma).epsilon(0.1));
    CHECK(f.bone_drift > 0);
  }
}

TEST_CASE("kinect noise figures: bone drift is the coefficient of variation of the lengths",
          "[posture]") {
  // Every bone's length alternates between L (1 - a) and L (1 + a): std / mean = a.
  const Skeleton s = procedural_motion(ProceduralMotionOptions{"calibrate", 0.1})[0];
  const double a = 0.1;
  std::vector<Skeleton> seq;
  for (int t = 0; t < 20; ++t) {
    const double k = t % 2 ? 1 + a : 1 - a;
    seq.push_back(((s.rowwise() - s.row(0)) * k).rowwise() + s.row(0));
  }
  CHECK(kinect_noise_figures({seq}).bone_drift == Approx(a).epsilon(1e-9));
}

TEST_CASE("kinect noise figures: no sequence of 3 frames is InvalidInput", "[posture]") {
  const Skeleton s = procedural_motion(ProceduralMotionOptions{"calibrate", 0.1})[0];
  CHECK_THROWS_AS(kinect_noise_figures({}), InvalidInput);
  CHECK_THROWS_AS(kinect_noise_figures({{s, s}, {s}}), InvalidInput);
  // Short sequences are skipped, not counted.
  const KinectNoiseFigures f = kinect_noise_figures({{s, s}, {s, s, s}});
  CHECK(f.sequences == 1);
  CHECK(f.frames == 3);
}
