// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/holt_filter.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/posture/random.h"
#include "support/test_skeletons.h"

using namespace morphkit;
using morphkit::test::shifted_skeleton;
using morphkit::test::with_noise;

namespace {}  // namespace

TEST_CASE("holt filter: a still skeleton stays where it is", "[posture]") {
  HoltFilter f;
  const JointStates tracked = JointStates::Constant(2);
  for (int i = 0; i < 10; ++i)
    CHECK((f.filter(shifted_skeleton(0), tracked) - shifted_skeleton(0)).norm() < 1e-12);
}

TEST_CASE("holt filter: never further than the max deviation from the raw joint", "[posture]") {
  HoltFilterOptions o;
  HoltFilter f(o);
  Random r(3);
  JointStates states = JointStates::Constant(2);
  for (int i = 0; i < 200; ++i) {
    const Skeleton raw = with_noise(shifted_skeleton(0.02 * i), 0.05, r);
    states[3] = i % 7 == 0 ? 1 : 2;
    const Skeleton out = f.filter(raw, states);
    for (int j = 0; j < kJointCount; ++j) {
      const double bound = (states[j] == 1 ? 2 : 1) * o.max_deviation;
      CHECK((out.row(j) - raw.row(j)).norm() <= bound + 1e-12);
    }
  }
}

TEST_CASE("holt filter: reduces jitter around a constant-velocity motion", "[posture]") {
  HoltFilter f;
  Random r(5);
  const JointStates tracked = JointStates::Constant(2);
  double raw_error = 0, filtered_error = 0;
  for (int i = 0; i < 300; ++i) {
    const Skeleton truth = shifted_skeleton(0.005 * i);
    const Skeleton raw = with_noise(truth, 0.01, r);
    const Skeleton out = f.filter(raw, tracked);
    if (i < 30) continue;
    raw_error += (raw - truth).rowwise().norm().mean();
    filtered_error += (out - truth).rowwise().norm().mean();
  }
  CHECK(filtered_error < 0.8 * raw_error);
}

TEST_CASE("holt filter: a not-tracked joint keeps the last output and restarts", "[posture]") {
  HoltFilter f;
  JointStates states = JointStates::Constant(2);
  const Skeleton first = f.filter(shifted_skeleton(0), states);
  Skeleton raw = shifted_skeleton(1);
  raw(4, 0) = std::nan("");
  states[4] = 0;
  const Skeleton second = f.filter(raw, states);
  CHECK(second.row(4) == first.row(4));
  states[4] = 2;
  // Restarted: the first frame after a gap is taken as it is.
  CHECK((f.filter(shifted_skeleton(2), states).row(4) - shifted_skeleton(2).row(4)).norm() < 1e-12);
}

TEST_CASE("holt filter: options out of range", "[posture]") {
  HoltFilterOptions o;
  o.smoothing = 1;
  CHECK_THROWS_AS(HoltFilter(o), InvalidInput);
  o = {};
  o.jitter_radius = 0;
  CHECK_THROWS_AS(HoltFilter(o), InvalidInput);
  o = {};
  o.prediction = -1;
  CHECK_THROWS_AS(HoltFilter(o), InvalidInput);
  o = {};
  o.max_deviation = std::nan("");
  CHECK_THROWS_AS(HoltFilter(o), InvalidInput);
}
