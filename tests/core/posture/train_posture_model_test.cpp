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
              std::vector<Skeleton>& mocap) {
  ProceduralMotionOptions m;
  m.kind = kind, m.seed = seed, m.seconds = seconds;
  const std::vector<Skeleton> truth = procedural_motion(m);
  KinectSimulatorOptions k;
  k.seed = seed + 100;
  const KinectSimulation sim = simulate_kinect(truth, k);
  kinect.insert(kinect.end(), sim.skeletons.begin(), sim.skeletons.end());
  mocap.insert(mocap.end(), truth.begin(), truth.end());
}

}  // namespace

TEST_CASE("posture model: training on simulated pairs lowers the eq. 5.23 error on others",
          "[posture][train]") {
  std::vector<Skeleton> train_k, train_m, test_k, test_m;
  for (const char* kind : {"walk", "wave", "turn"}) {
    simulate(kind, 1, 15, train_k, train_m);
    simulate(kind, 2, 10, test_k, test_m);
  }
  PostureModelOptions o;
  o.mixture.regions = 15;
  o.mixture.samples = 40;
  std::vector<JointTrainingStats> stats;
  const PostureModel model = train_posture_model(train_k, train_m, o, &stats);
  REQUIRE(model.joints.size() == kJointCount);
  REQUIRE(stats.size() == kJointCount);

  std::vector<Skeleton> kinect_space, corrected, truth;
  for (std::size_t i = 0; i < test_k.size(); ++i) {
    const Normalisation t = Normalisation::of(test_k[i]);
    kinect_space.push_back(model.to_model_space(test_k[i]));
    truth.push_back(retarget(t.apply(test_m[i]), bone_lengths(model.reference)));
    corrected.push_back(model.correct_in_model_space(test_k[i]));
  }
  const double before = posture_error(kinect_space, truth), after = posture_error(corrected, truth);
  WARN("eq. 5.23 error on unseen simulated pairs: Kinect " << before << " m, corrected " << after
                                                           << " m");
  CHECK(after < 0.8 * before);
}

TEST_CASE("posture model: fewer frames than regions is InvalidInput", "[posture][train]") {
  std::vector<Skeleton> k, m;
  simulate("walk", 1, 0.5, k, m);
  PostureModelOptions o;
  o.mixture.regions = 30;
  CHECK_THROWS_AS(train_posture_model(k, m, o), InvalidInput);
  m.pop_back();
  CHECK_THROWS_AS(train_posture_model(k, m, o), InvalidInput);
}
