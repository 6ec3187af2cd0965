// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/one_euro_filter.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/posture/random.h"
#include "support/test_skeletons.h"

using namespace morphkit;
using morphkit::test::shifted_skeleton;
using morphkit::test::with_noise;

namespace {

// Mean joint error of the filter against the truth after a warm-up, for noise `sigma` around a
// motion of `speed` m/s.
double error(OneEuroFilter f, double speed, double sigma, double* raw_error) {
  Random r(7);
  const JointStates tracked = JointStates::Constant(2);
  double e = 0, raw = 0;
  for (int i = 0; i < 300; ++i) {
    const Skeleton truth = shifted_skeleton(speed * i / 30);
    const Skeleton x = with_noise(truth, sigma, r);
    const Skeleton out = f.filter(x, tracked);
    if (i < 30) continue;
    e += (out - truth).rowwise().norm().mean();
    raw += (x - truth).rowwise().norm().mean();
  }
  *raw_error = raw;
  return e;
}

}  // namespace

TEST_CASE("one-euro filter: a still skeleton stays where it is", "[posture]") {
  OneEuroFilter f;
  const JointStates tracked = JointStates::Constant(2);
  for (int i = 0; i < 10; ++i)
    CHECK((f.filter(shifted_skeleton(0), tracked) - shifted_skeleton(0)).norm() < 1e-12);
}

TEST_CASE("one-euro filter: removes jitter at rest, follows fast motion", "[posture]") {
  double raw = 0;
  const double at_rest = error(OneEuroFilter(), 0.0, 0.01, &raw);
  CHECK(at_rest < 0.5 * raw);
  // Fast and noiseless: the speed raises the cutoff, so the lag stays small; with beta = 0 the
  // lag of the 1 Hz low-pass is larger.
  OneEuroFilterOptions still;
  still.beta = 0;
  const double adaptive = error(OneEuroFilter(), 2.0, 0.0, &raw);
  const double fixed = error(OneEuroFilter(still), 2.0, 0.0, &raw);
  CHECK(adaptive < 0.5 * fixed);
}

TEST_CASE("one-euro filter: a not-tracked joint keeps the last output", "[posture]") {
  OneEuroFilter f;
  JointStates states = JointStates::Constant(2);
  const Skeleton first = f.filter(shifted_skeleton(0), states);
  Skeleton raw = shifted_skeleton(1);
  raw(7, 2) = std::nan("");
  const Skeleton second = f.filter(raw, states);
  CHECK(second.row(7) == first.row(7));
  CHECK(second.row(6) != first.row(6));
}

TEST_CASE("one-euro filter: options out of range", "[posture]") {
  OneEuroFilterOptions o;
  o.min_cutoff = 0;
  CHECK_THROWS_AS(OneEuroFilter(o), InvalidInput);
  o = {};
  o.beta = -1;
  CHECK_THROWS_AS(OneEuroFilter(o), InvalidInput);
  o = {};
  o.rate = std::nan("");
  CHECK_THROWS_AS(OneEuroFilter(o), InvalidInput);
}
