// SPDX-License-Identifier: GPL-3.0-or-later
// End to end on simulated pairs: training lowers the reconstruction error of thesis eq. 5.23 on
// other simulated pairs (other seeds: other step lengths, phases and noise).
#include "core/posture/train_posture_model.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/posture/kinect_simulator.h"
#include "core/posture/normalisation.h"
#include "core/posture/posture_error.h"
#include "core/posture/procedural_motion.h"
#include "core/posture/retarget.h"

using namespace morphkit;

namespace {

void simulate(const char* kind, std::uint64_t seed, double seconds, std::vector<Skeleton>& kinect,
              std::vector<JointStates>& states, std::vector<Skeleton>& mocap) {
  ProceduralMotionOptions m;
  m.kind = kind, m.seed = seed, m.seconds = seconds;
  const std::vector<Skeleton> truth = procedural_motion(m);
  KinectSimulatorOptions k;
  k.seed = seed + 100;
  const KinectSimulation sim = simulate_kinect(truth, k);
  kinect.insert(kinect.end(), sim.skeletons.begin(), sim.skeletons.end());
  states.insert(states.end(), sim.states.begin(), sim.states.end());
  mocap.insert(mocap.end(), truth.begin(), truth.end());
}

}  // namespace

TEST_CASE("posture model: training on simulated pairs lowers the eq. 5.23 error on others",
          "[posture][train]") {
  std::vector<Skeleton> train_k, train_m, test_k, test_m;
  std::vector<JointStates> train_s, test_s;
  for (const char* kind : {"walk", "wave", "turn"}) {
    simulate(kind, 1, 15, train_k, train_s, train_m);
    simulate(kind, 2, 10, test_k, test_s, test_m);
  }
  PostureModelOptions o;
  o.mixture.regions = 15;
  o.mixture.samples = 40;
  std::vector<JointTrainingStats> stats;
  const PostureModel model = train_posture_model(train_k, train_s, train_m, o, &stats);
  REQUIRE(model.joints.size() == kJointCount);
  REQUIRE(stats.size() == kJointCount);

  std::vector<Skeleton> kinect_space, corrected, truth;
  for (std::size_t i = 0; i < test_k.size(); ++i) {
    const Normalisation t = Normalisation::of(test_k[i]);
    kinect_space.push_back(model.to_model_space(test_k[i]));
    truth.push_back(retarget(t.apply(test_m[i]), bone_lengths(model.reference)));
    corrected.push_back(model.correct_in_model_space(test_k[i], test_s[i]));
  }
  const double before = posture_error(kinect_space, truth), after = posture_error(corrected, truth);
  WARN("eq. 5.23 error on unseen simulated pairs: Kinect " << before << " m, corrected " << after
                                                           << " m");
  CHECK(after < 0.8 * before);
  // Back views (the limbs swapped and inferred): normalised, they look like front views, and
  // only the tracking-state features let the model tell them apart.
  std::vector<Skeleton> back_kinect, back_corrected, back_truth;
  for (std::size_t i = 0; i < test_k.size(); ++i) {
    if ((test_s[i].array() == 1).count() < 16) continue;
    back_kinect.push_back(kinect_space[i]);
    back_corrected.push_back(corrected[i]);
    back_truth.push_back(truth[i]);
  }
  REQUIRE(back_truth.size() > 100);
  const double back_before = posture_error(back_kinect, back_truth);
  const double back_after = posture_error(back_corrected, back_truth);
  WARN("back views (" << back_truth.size() << " frames): Kinect " << back_before << " m, corrected "
                      << back_after << " m");
  CHECK(back_after < 0.5 * back_before);
}

TEST_CASE("posture model: fewer frames than regions, or counts that differ, is InvalidInput",
          "[posture][train]") {
  std::vector<Skeleton> k, m;
  std::vector<JointStates> s;
  simulate("walk", 1, 0.5, k, s, m);
  PostureModelOptions o;
  o.mixture.regions = 30;
  CHECK_THROWS_AS(train_posture_model(k, s, m, o), InvalidInput);
  o.mixture.regions = 3;
  CHECK_NOTHROW(train_posture_model(k, s, m, o));
  s.pop_back();
  CHECK_THROWS_AS(train_posture_model(k, s, m, o), InvalidInput);
  s.push_back(s.back());
  m.pop_back();
  CHECK_THROWS_AS(train_posture_model(k, s, m, o), InvalidInput);
}
