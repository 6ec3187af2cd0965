// SPDX-License-Identifier: GPL-3.0-or-later
// Joint reliability after Shum et al. 2013: behaviour, kinematics and tracking state.
#include "core/posture/joint_reliability.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/posture/kinect_simulator.h"
#include "core/posture/procedural_motion.h"

using namespace morphkit;

TEST_CASE("joint reliability: each part lowers it as documented", "[posture]") {
  const std::vector<Skeleton> walk = procedural_motion({});
  const Skeleton& a = walk[10];
  const BoneLengths l0 = bone_lengths(a);
  const JointStates tracked = JointStates::Constant(2);
  // A first frame, tracked, with the calibrated lengths: fully reliable.
  Reliability r = joint_reliability(a, tracked, nullptr, nullptr, l0);
  CHECK(r.minCoeff() == 1.0);
  // Tracking state: inferred 0.5, not tracked 0.
  JointStates s = tracked;
  s[7] = 1, s[11] = 0;
  r = joint_reliability(a, s, nullptr, nullptr, l0);
  CHECK(r[7] == 0.5);
  CHECK(r[11] == 0.0);
  CHECK(r[3] == 1.0);
  // Kinematics: the forearm 15% longer costs both of its joints half their reliability.
  Skeleton b = a;
  b.row(7) = b.row(6) + 1.15 * (a.row(7) - a.row(6));
  r = joint_reliability(b, tracked, nullptr, nullptr, l0);
  CHECK(r[7] == Catch::Detail::Approx(0.5));
  CHECK(r[6] == Catch::Detail::Approx(0.5));
  CHECK(r[0] == 1.0);
  // Behaviour: a joint jumping back against its motion is unreliable; smooth motion is not.
  Skeleton p0 = a, p1 = a, p2 = a;
  p1.row(11) += Eigen::RowVector3d(0.05, 0, 0);
  p2.row(11) = p1.row(11) + Eigen::RowVector3d(0.05, 0, 0);
  r = joint_reliability(p2, tracked, &p1, &p0, bone_lengths(p2));
  CHECK(r[11] == 1.0);
  p2.row(11) = p1.row(11) - Eigen::RowVector3d(0.05, 0.01, 0);
  r = joint_reliability(p2, tracked, &p1, &p0, bone_lengths(p2));
  CHECK(r[11] == 0.0);
  for (std::size_t t = 2; t < walk.size(); ++t) {
    r = joint_reliability(walk[t], tracked, &walk[t - 1], &walk[t - 2], bone_lengths(walk[0]));
    REQUIRE(r.minCoeff() >= 0.0);
    REQUIRE(r.maxCoeff() <= 1.0);
  }
}

// The simulator puts the large errors where a real Kinect v1 does, on the joints it reports as
// inferred (occluded, or swapped on a back view), so that the reliability tells them apart
// (docs/man/posture-sim.md): on a turn, inferred joints are far worse than tracked ones and the
// reliability is clearly anti-correlated with the raw joint error.
TEST_CASE("joint reliability: tracks the simulated Kinect error on a turn", "[posture]") {
  ProceduralMotionOptions m;
  m.kind = "turn", m.seconds = 6, m.seed = 4;
  const std::vector<Skeleton> truth = procedural_motion(m);
  KinectSimulatorOptions k;
  k.seed = 4;
  const KinectSimulation sim = simulate_kinect(truth, k);
  BoneLengths l0 = BoneLengths::Zero();
  for (int f = 0; f < 30; ++f) l0 += bone_lengths(sim.skeletons[f]) / 30.0;
  double sum_r = 0, sum_e = 0, sum_rr = 0, sum_ee = 0, sum_re = 0, n = 0;
  double error[3] = {0, 0, 0}, count[3] = {0, 0, 0};
  for (std::size_t f = 2; f < sim.skeletons.size(); ++f) {
    const Reliability r = joint_reliability(sim.skeletons[f], sim.states[f], &sim.skeletons[f - 1],
                                            &sim.skeletons[f - 2], l0);
    for (int j = 0; j < kJointCount; ++j) {
      const double e = (sim.skeletons[f].row(j) - truth[f].row(j)).norm();
      sum_r += r[j], sum_e += e, sum_rr += r[j] * r[j], sum_ee += e * e, sum_re += r[j] * e, ++n;
      error[sim.states[f][j]] += e, ++count[sim.states[f][j]];
    }
  }
  const double cov = sum_re / n - sum_r / n * (sum_e / n);
  const double correlation = cov / std::sqrt((sum_rr / n - sum_r * sum_r / (n * n)) *
                                             (sum_ee / n - sum_e * sum_e / (n * n)));
  WARN("correlation " << correlation << "; mean raw error inferred " << error[1] / count[1]
                      << " m, tracked " << error[2] / count[2] << " m");
  REQUIRE(count[1] > 0);
  CHECK(error[1] / count[1] > 3 * error[2] / count[2]);
  CHECK(correlation < -0.3);
  // The old model (swapped joints tracked, inferred ones with 3 x the jitter) is still there.
  k.confusion_inferred = false, k.inferred_jitter = 0;
  const KinectSimulation old = simulate_kinect(truth, k);
  int inferred = 0;
  for (const JointStates& s : old.states) inferred += static_cast<int>((s.array() == 1).count());
  CHECK(inferred < sim.occluded);
  CHECK(old.confused == sim.confused);
}
