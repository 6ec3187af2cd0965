// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/posture_error.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/posture/posture_error_profile.h"
#include "core/posture/procedural_motion.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("posture error: eq. 5.23 of a uniform shift is its length", "[posture]") {
  ProceduralMotionOptions o;
  o.seconds = 1;
  const std::vector<Skeleton> a = procedural_motion(o);
  std::vector<Skeleton> b = a;
  for (Skeleton& s : b) s.rowwise() += Eigen::RowVector3d(0.03, 0, -0.04);
  CHECK(posture_error(a, b) == Approx(0.05).epsilon(1e-12));
  CHECK(posture_error(a, a) == 0);
  CHECK(posture_error(a, b) == posture_error_profile(a, b).overall);
}

TEST_CASE("posture error: obeys the triangle inequality; bad sequences throw", "[posture]") {
  ProceduralMotionOptions o;
  o.seconds = 1;
  const std::vector<Skeleton> a = procedural_motion(o);
  o.seed = 2;
  const std::vector<Skeleton> b = procedural_motion(o);
  o.kind = "wave";
  const std::vector<Skeleton> c = procedural_motion(o);
  CHECK(posture_error(a, c) <= posture_error(a, b) + posture_error(b, c) + 1e-12);
  CHECK_THROWS_AS(posture_error(a, std::vector<Skeleton>(a.begin(), a.end() - 1)), InvalidInput);
}
