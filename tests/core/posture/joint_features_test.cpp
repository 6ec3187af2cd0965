// SPDX-License-Identifier: GPL-3.0-or-later
// The GP input of a joint: positions of the joint and its bone neighbours, then the two
// tracking-state features that tell a Kinect back view (swapped, inferred limbs) from a front view.
#include "core/posture/joint_features.h"

#include <catch2/catch.hpp>

#include "core/posture/procedural_motion.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("joint features: positions of the joint and its bone neighbours, then the states",
          "[posture]") {
  ProceduralMotionOptions m;
  m.seconds = 0.1;
  const Skeleton s = procedural_motion(m)[0];
  const JointStates tracked = JointStates::Constant(2);
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::RowVectorXd x = joint_features(s, tracked, j);
    const std::vector<int> neighbours = bone_neighbours(j);
    REQUIRE(x.size() == joint_feature_dimension(j));
    REQUIRE(x.size() == 3 * (1 + static_cast<int>(neighbours.size())) + 2);
    CHECK(x.head<3>() == s.row(j));
    for (std::size_t k = 0; k < neighbours.size(); ++k)
      CHECK(x.segment<3>(3 * (k + 1)) == s.row(neighbours[k]));
    CHECK(x.tail<2>().isZero());
  }
}

TEST_CASE("joint features: inferred joints set the state features, not-tracked ones do not",
          "[posture]") {
  ProceduralMotionOptions m;
  m.seconds = 0.1;
  const Skeleton s = procedural_motion(m)[0];
  // A back view as a Kinect v1 reports it: the 16 limb joints inferred (kinect_simulator.h).
  JointStates back = JointStates::Constant(1);
  for (int j : {0, 1, 2, 3}) back[j] = 2;
  const Eigen::RowVectorXd hand = joint_features(s, back, 11);
  const Eigen::RowVectorXd spine = joint_features(s, back, 1);
  CHECK(hand.tail<2>()(0) == kStateFeatureScale);
  CHECK(hand.tail<2>()(1) == Approx(kStateFeatureScale * 16 / 20.0));
  CHECK(spine.tail<2>()(0) == 0);
  CHECK(spine.tail<2>()(1) == Approx(kStateFeatureScale * 16 / 20.0));
  CHECK(joint_features_inferred(hand));
  CHECK_FALSE(joint_features_inferred(spine));
  // The positions are the same as in a front view: only the states tell the two apart.
  const Eigen::RowVectorXd front = joint_features(s, JointStates::Constant(2), 11);
  CHECK(hand.head(hand.size() - 2) == front.head(front.size() - 2));
  CHECK((hand - front).norm() > 1.0 * kStateFeatureScale);
  // Not tracked (state 0): filled by posture-correct from the bones, counted as tracked.
  JointStates lost = JointStates::Constant(2);
  lost[11] = 0;
  CHECK(joint_features(s, lost, 11) == front);
}
