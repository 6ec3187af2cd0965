// SPDX-License-Identifier: GPL-3.0-or-later
// Joint reliability after Shum et al. 2013: behaviour, kinematics and tracking state.
#include "core/posture/joint_reliability.h"

#include <catch2/catch.hpp>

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
