// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/kinect_simulator.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/posture/kinect_noise_figures.h"
#include "core/posture/procedural_motion.h"

using Catch::Detail::Approx;
using namespace morphkit;

namespace {

std::vector<Skeleton> motion(const char* kind, double seconds) {
  ProceduralMotionOptions o;
  o.kind = kind;
  o.seconds = seconds;
  return procedural_motion(o);
}

}  // namespace

TEST_CASE("kinect simulator: one frame per input, deterministic per seed", "[posture]") {
  const std::vector<Skeleton> truth = motion("walk", 3);
  const KinectSimulation a = simulate_kinect(truth), b = simulate_kinect(truth);
  REQUIRE(a.skeletons.size() == truth.size());
  REQUIRE(a.states.size() == truth.size());
  for (std::size_t t = 0; t < truth.size(); ++t) {
    CHECK(a.skeletons[t] == b.skeletons[t]);
    CHECK(((a.states[t].array() == 1) || (a.states[t].array() == 2)).all());
  }
  KinectSimulatorOptions other;
  other.seed = 2;
  CHECK(simulate_kinect(truth, other).skeletons[10] != a.skeletons[10]);
  CHECK(simulate_kinect({}).skeletons.empty());
}

TEST_CASE("kinect simulator: without noise, tracked joints are the input", "[posture]") {
  const std::vector<Skeleton> truth = motion("calibrate", 2);
  KinectSimulatorOptions o;
  o.jitter = 0, o.bone_drift = 0, o.surface_bias = 0, o.inferred_jitter = 0;
  o.occlusion_bias = 0;
  const KinectSimulation sim = simulate_kinect(truth, o);
  int tracked = 0;
  for (std::size_t t = 0; t < truth.size(); ++t)
    for (int j = 0; j < kJointCount; ++j) {
      if (sim.states[t][j] != 2) continue;
      ++tracked;
      CHECK((sim.skeletons[t].row(j) - truth[t].row(j)).norm() < 1e-12);
    }
  CHECK(tracked > 0.9 * truth.size() * kJointCount);  // arms held away: nothing hides
  CHECK(sim.confused == 0);
}

TEST_CASE("kinect simulator: the calibrated jitter is what the noise figures measure",
          "[posture]") {
  const std::vector<Skeleton> truth = motion("calibrate", 10);
  KinectSimulatorOptions o;
  o.bone_drift = 0, o.surface_bias = 0;
  o.jitter = 0.004;
  const KinectNoiseFigures f = kinect_noise_figures({simulate_kinect(truth, o).skeletons});
  CHECK(f.jitter == Approx(o.jitter).epsilon(0.2));
}

TEST_CASE("kinect simulator: facing away swaps left and right, reported inferred", "[posture]") {
  const std::vector<Skeleton> truth = motion("turn", 10);
  const KinectSimulation sim = simulate_kinect(truth);
  const int frames = static_cast<int>(truth.size());
  CHECK(sim.confused > frames / 3);
  CHECK(sim.confused < 2 * frames / 3);
  CHECK(sim.occluded >= 16 * sim.confused);  // the 16 swapped joints of each confused frame
  KinectSimulatorOptions o;
  o.left_right_confusion = false;
  CHECK(simulate_kinect(truth, o).confused == 0);
}
