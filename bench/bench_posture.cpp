// SPDX-License-Identifier: GPL-3.0-or-later
// Posture models on simulated Kinect/mocap pairs (walk, wave and turn in equal parts).
// Training: the local GP mixture (Q = 30, S = 50, all 20 joints) at 500, 1000 and 2500 frames,
// side by side with the full-GP baseline (one GP on every frame per joint). The full GP costs
// O(n^3) per likelihood evaluation, so it is capped at 10 L-BFGS-B iterations per joint (the
// mixture uses its default 50), as the names say; BM_FullGpOneJoint times one joint (HandRight)
// and BM_FullGpModel all 20 (500 and 1000 frames only: 2500 takes about 20 minutes).
// Correction: frames per second of PostureCorrector (Q = 30, S = 50, L = 9, 20 joints, all three
// terms), with the full GP for comparison, and the cost of one incremental append.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/posture/joint_features.h"
#include "core/posture/kinect_simulator.h"
#include "core/posture/local_gp_mixture.h"
#include "core/posture/normalisation.h"
#include "core/posture/posture_corrector.h"
#include "core/posture/procedural_motion.h"
#include "core/posture/random.h"
#include "core/posture/retarget.h"
#include "core/posture/train_posture_model.h"

namespace {

using namespace morphkit;

struct Pairs {
  std::vector<Skeleton> kinect, mocap;
  std::vector<JointStates> states;
};

Pairs simulated(int frames, std::uint64_t seed = 1) {
  Pairs p;
  for (const char* kind : {"walk", "wave", "turn"}) {
    ProceduralMotionOptions m;
    m.kind = kind;
    m.seed = seed;
    m.seconds = frames / 3 / 30.0 + 0.02;
    const std::vector<Skeleton> truth = procedural_motion(m);
    KinectSimulatorOptions k;
    k.seed = seed + 100;
    const KinectSimulation sim = simulate_kinect(truth, k);
    p.kinect.insert(p.kinect.end(), sim.skeletons.begin(), sim.skeletons.end());
    p.states.insert(p.states.end(), sim.states.begin(), sim.states.end());
    p.mocap.insert(p.mocap.end(), truth.begin(), truth.end());
  }
  p.kinect.resize(frames);
  p.mocap.resize(frames);
  p.states.resize(frames);
  return p;
}

PostureModelOptions full_gp(int iterations) {
  PostureModelOptions o;
  o.full = true;
  o.mixture.fit.max_iterations = iterations;
  return o;
}

void BM_LocalGpMixtureModel(benchmark::State& state) {
  const Pairs p = simulated(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        train_posture_model(p.kinect, p.states, p.mocap, PostureModelOptions{}));
  }
  state.counters["joints"] = kJointCount;
}

void BM_FullGpModel_10Iterations(benchmark::State& state) {
  const Pairs p = simulated(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(train_posture_model(p.kinect, p.states, p.mocap, full_gp(10)));
  state.counters["joints"] = kJointCount;
}

void BM_FullGpOneJoint_10Iterations(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), joint = 11;
  const Pairs p = simulated(n);
  Eigen::MatrixXd X(n, joint_feature_dimension(joint)), Y(n, 3);
  for (int i = 0; i < n; ++i) {
    const Normalisation t = Normalisation::of(p.kinect[i]);
    const BoneLengths l = bone_lengths(p.mocap[0]);
    const Skeleton k = retarget(t.apply(p.kinect[i]), l), m = retarget(t.apply(p.mocap[i]), l);
    X.row(i) = joint_features(k, p.states[i], joint);
    Y.row(i) = m.row(joint) - k.row(joint);
  }
  LocalGpMixtureOptions o;
  o.regions = 1, o.samples = 0, o.fit.max_iterations = 10;
  for (auto _ : state) benchmark::DoNotOptimize(LocalGpMixture::train(X, Y, o));
  state.counters["joints"] = 1;
}

// Frames per second of posture-correct's core; range(0) = 1 for the full GP baseline.
void BM_CorrectFrame(benchmark::State& state) {
  const bool full = state.range(0) == 1;
  const Pairs train = simulated(full ? 1000 : 2500), test = simulated(300, 2);
  const PostureModel model = train_posture_model(train.kinect, train.states, train.mocap,
                                                 full ? full_gp(10) : PostureModelOptions{});
  PostureCorrector corrector(model);  // L = 9, w = 0.6 / 0.2 / 0.2
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(corrector.correct(test.kinect[i], test.states[i]));
    i = (i + 1) % test.kinect.size();
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(full ? "full GP, 1000 training frames" : "Q=30 S=50 L=9, 2500 training frames");
}

// One incremental append (eqs. 5.15-5.17) to a local GP of S samples, 15 input dimensions.
void BM_IncrementalAppend(benchmark::State& state) {
  const int s = static_cast<int>(state.range(0)), d = 15;
  Random r(1);
  Eigen::MatrixXd X(s + 1, d), Y(s + 1, 3);
  for (int i = 0; i <= s; ++i) {
    for (int c = 0; c < d; ++c) X(i, c) = 0.2 * r.normal();
    for (int c = 0; c < 3; ++c) Y(i, c) = 0.02 * r.normal();
  }
  GpHyperparameters h;
  h.theta0 = 1e-3, h.theta1 = 1e-4, h.beta = 1e4;
  h.w = Eigen::VectorXd::Constant(d, 5.0);
  const GaussianProcess base(X.topRows(s), Y.topRows(s), h);
  for (auto _ : state) {
    state.PauseTiming();
    GaussianProcess gp = base;
    state.ResumeTiming();
    gp.append(X.row(s), Y.row(s));
    benchmark::DoNotOptimize(gp.alpha().data());
  }
}

BENCHMARK(BM_LocalGpMixtureModel)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2500)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK(BM_FullGpModel_10Iterations)
    ->Arg(500)
    ->Arg(1000)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK(BM_FullGpOneJoint_10Iterations)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2500)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK(BM_CorrectFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IncrementalAppend)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
