// SPDX-License-Identifier: GPL-3.0-or-later
// Posture-model training time on simulated Kinect/mocap pairs (walk, wave and turn in equal
// parts): the local GP mixture (Q = 30, S = 50, all 20 joints) at 500, 1000 and 2500 frames,
// against the full-GP baseline (one GP on every frame). The full GP costs O(n^3) per likelihood
// evaluation, so it is timed on one joint (HandRight, 6 input dimensions) with at most 10
// L-BFGS-B iterations; multiply by 20 joints (and more iterations) for a whole model.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/posture/joint_features.h"
#include "core/posture/kinect_simulator.h"
#include "core/posture/local_gp_mixture.h"
#include "core/posture/normalisation.h"
#include "core/posture/procedural_motion.h"
#include "core/posture/retarget.h"
#include "core/posture/train_posture_model.h"

namespace {

using namespace morphkit;

struct Pairs {
  std::vector<Skeleton> kinect, mocap;
};

Pairs simulated(int frames) {
  Pairs p;
  for (const char* kind : {"walk", "wave", "turn"}) {
    ProceduralMotionOptions m;
    m.kind = kind;
    m.seconds = frames / 3 / 30.0 + 0.02;
    const std::vector<Skeleton> truth = procedural_motion(m);
    const KinectSimulation sim = simulate_kinect(truth);
    p.kinect.insert(p.kinect.end(), sim.skeletons.begin(), sim.skeletons.end());
    p.mocap.insert(p.mocap.end(), truth.begin(), truth.end());
  }
  p.kinect.resize(frames);
  p.mocap.resize(frames);
  return p;
}

void BM_LocalGpMixtureModel(benchmark::State& state) {
  const Pairs p = simulated(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(train_posture_model(p.kinect, p.mocap, PostureModelOptions{}));
  }
  state.counters["joints"] = kJointCount;
}

void BM_FullGpOneJoint(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), joint = 11;
  const Pairs p = simulated(n);
  Eigen::MatrixXd X(n, joint_feature_dimension(joint)), Y(n, 3);
  for (int i = 0; i < n; ++i) {
    const Normalisation t = Normalisation::of(p.kinect[i]);
    const BoneLengths l = bone_lengths(p.mocap[0]);
    const Skeleton k = retarget(t.apply(p.kinect[i]), l), m = retarget(t.apply(p.mocap[i]), l);
    X.row(i) = joint_features(k, joint);
    Y.row(i) = m.row(joint) - k.row(joint);
  }
  LocalGpMixtureOptions o;
  o.regions = 1, o.samples = 0, o.fit.max_iterations = 10;
  for (auto _ : state) benchmark::DoNotOptimize(LocalGpMixture::train(X, Y, o));
  state.counters["joints"] = 1;
}

BENCHMARK(BM_LocalGpMixtureModel)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2500)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK(BM_FullGpOneJoint)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2500)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
