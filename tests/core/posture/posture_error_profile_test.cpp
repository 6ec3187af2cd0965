// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/posture_error_profile.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

TEST_CASE("posture error profile: a known displacement per joint and frame", "[posture]") {
  std::vector<Skeleton> a(2, Skeleton::Zero()), b = a;
  b[0].row(3) << 0.3, 0.4, 0;  // 0.5 m at joint 3 in frame 0
  b[1].row(3) << 0, 0, -0.1;   // 0.1 m at joint 3 in frame 1
  b[1].row(7) << 0, 0.2, 0;    // 0.2 m at joint 7 in frame 1
  const PostureErrorProfile p = posture_error_profile(a, b);
  REQUIRE(p.frames.size() == 2);
  CHECK(p.frames[0] == Approx(0.5 / 20));
  CHECK(p.frames[1] == Approx(0.3 / 20));
  CHECK(p.joints[3] == Approx(0.3));
  CHECK(p.joints[7] == Approx(0.1));
  CHECK(p.joints[0] == 0);
  CHECK(p.overall == Approx(0.8 / 40));
}

TEST_CASE("posture error profile: symmetric, the means agree, zero for equal sequences",
          "[posture]") {
  Random r(61);
  std::vector<Skeleton> a, b;
  for (int t = 0; t < 15; ++t) {
    Skeleton s, u;
    for (int j = 0; j < kJointCount; ++j)
      for (int c = 0; c < 3; ++c) s(j, c) = r.normal(), u(j, c) = s(j, c) + 0.01 * r.normal();
    a.push_back(s), b.push_back(u);
  }
  const PostureErrorProfile p = posture_error_profile(a, b), q = posture_error_profile(b, a);
  CHECK(p.overall == Approx(q.overall).epsilon(1e-14));
  double frame_mean = 0;
  for (double f : p.frames) frame_mean += f / p.frames.size();
  CHECK(p.overall == Approx(frame_mean).epsilon(1e-12));
  CHECK(p.overall == Approx(p.joints.mean()).epsilon(1e-14));
  CHECK(p.overall > 0);
  CHECK(posture_error_profile(a, a).overall == 0);
}

TEST_CASE("posture error profile: a constant translation is all mean offset", "[posture]") {
  Random r(62);
  std::vector<Skeleton> a, b, noisy;
  const Eigen::RowVector3d shift(0.01, -0.02, 0.05);
  for (int t = 0; t < 10; ++t) {
    Skeleton s, e;
    for (int j = 0; j < kJointCount; ++j)
      for (int c = 0; c < 3; ++c) s(j, c) = r.normal(), e(j, c) = 0.01 * r.normal();
    b.push_back(s), a.push_back(s.rowwise() + shift), noisy.push_back(s + e);
  }
  const PostureErrorProfile p = posture_error_profile(a, b);
  CHECK((p.mean_offset - shift).norm() < 1e-12);
  CHECK(p.overall == Approx(shift.norm()));
  CHECK(p.without_mean_offset < 1e-12);
  // Noise alone: a small mean offset, and the error without it is the error of the sequence
  // moved back by it.
  const PostureErrorProfile q = posture_error_profile(noisy, b);
  CHECK(q.mean_offset.norm() < 0.01);
  CHECK(q.without_mean_offset > 0);
  std::vector<Skeleton> centred;
  for (const Skeleton& s : noisy) centred.push_back(s.rowwise() - q.mean_offset);
  CHECK(q.without_mean_offset == Approx(posture_error_profile(centred, b).overall));
}

TEST_CASE("posture error profile: empty or unequal sequences throw", "[posture]") {
  const std::vector<Skeleton> one(1, Skeleton::Zero()), two(2, Skeleton::Zero());
  CHECK_THROWS_AS(posture_error_profile(one, two), InvalidInput);
  CHECK_THROWS_AS(posture_error_profile({}, {}), InvalidInput);
}
