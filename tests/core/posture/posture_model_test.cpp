// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/posture_model.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/posture/joint_features.h"
#include "core/posture/kinect_simulator.h"
#include "core/posture/normalisation.h"
#include "core/posture/procedural_motion.h"
#include "core/posture/train_posture_model.h"

using namespace morphkit;

namespace {

struct Trained {
  std::vector<Skeleton> kinect, mocap;
  std::vector<JointStates> states;
  PostureModel model;
};

const Trained& trained() {
  static const Trained t = [] {
    Trained r;
    ProceduralMotionOptions m;
    m.seconds = 2;
    r.mocap = procedural_motion(m);
    const KinectSimulation sim = simulate_kinect(r.mocap);
    r.kinect = sim.skeletons, r.states = sim.states;
    PostureModelOptions o;
    o.mixture.regions = 2;
    o.mixture.samples = 20;
    r.model = train_posture_model(r.kinect, r.states, r.mocap, o);
    return r;
  }();
  return t;
}

}  // namespace

TEST_CASE("posture model: model space is normalised and has the reference bone lengths",
          "[posture]") {
  const Trained& t = trained();
  for (std::size_t i = 0; i < t.kinect.size(); i += 7) {
    const Skeleton k = t.model.to_model_space(t.kinect[i]);
    CHECK(k.row(0).norm() < 1e-12);  // the root at the origin
    CHECK((bone_lengths(k) - bone_lengths(t.model.reference))
              .tail(kJointCount - 1)
              .cwiseAbs()
              .maxCoeff() < 1e-12);
    // The normalised frame of the same posture, up to the bone lengths: directions kept.
    const Skeleton n = Normalisation::of(t.kinect[i]).apply(t.kinect[i]);
    for (int j = 1; j < kJointCount; ++j) {
      const int p = kJointParent[j];
      CHECK((k.row(j) - k.row(p)).normalized().dot((n.row(j) - n.row(p)).normalized()) > 1 - 1e-12);
    }
  }
}

TEST_CASE("posture model: the correction adds each joint's predicted offset", "[posture]") {
  const Trained& t = trained();
  const std::size_t i = 10;
  const Skeleton k = t.model.to_model_space(t.kinect[i]);
  const Skeleton c = t.model.correct_in_model_space(t.kinect[i], t.states[i]);
  for (int j = 0; j < kJointCount; ++j) {
    Eigen::RowVectorXd offset;
    t.model.joints[j].predict(joint_features(k, t.states[i], j), &offset, nullptr);
    CHECK((c.row(j) - k.row(j) - offset.head<3>()).norm() < 1e-12);
  }
  PostureModel empty = t.model;
  empty.joints.pop_back();
  CHECK_THROWS_AS(empty.correct_in_model_space(t.kinect[i], t.states[i]), InvalidInput);
}
