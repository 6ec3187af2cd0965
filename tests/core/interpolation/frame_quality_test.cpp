// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/frame_quality.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

namespace {

// A unit square in two triangles.
void square(Points2& V, Triangles& F) {
  V.resize(4, 2);
  V << 0, 0, 1, 0, 1, 1, 0, 1;
  F.resize(2, 3);
  F << 0, 1, 2, 0, 2, 3;
}

}  // namespace

TEST_CASE("frame quality: a similarity transform has no distortion", "[interpolation]") {
  Points2 V;
  Triangles F;
  square(V, F);
  Random r(81);
  for (int i = 0; i < 20; ++i) {
    const double phi = r.uniform(0, 2 * kPi), s = r.uniform(0.5, 3);
    Eigen::Matrix2d R;
    R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
    const Points2 frame = ((V * (s * R).transpose()).rowwise() + Eigen::RowVector2d(3, -1)).eval();
    const FrameQuality q = frame_quality(V, frame, F);
    CHECK(q.inverted == 0);
    CHECK(q.min_angle == Approx(45).epsilon(1e-12));
    CHECK(q.max_distortion == Approx(1).epsilon(1e-9));
    CHECK(q.mean_distortion == Approx(1).epsilon(1e-9));
    CHECK(q.min_singular == Approx(s).epsilon(1e-9));
    CHECK(q.max_singular == Approx(s).epsilon(1e-9));
    CHECK(q.area_ratio == Approx(s * s).epsilon(1e-12));
  }
}

TEST_CASE("frame quality: a stretch and a fold", "[interpolation]") {
  Points2 V;
  Triangles F;
  square(V, F);
  Points2 stretched = V;
  stretched.col(0) *= 3;  // singular values 3 and 1
  FrameQuality q = frame_quality(V, stretched, F);
  CHECK(q.max_distortion == Approx(3).epsilon(1e-12));
  CHECK(q.mean_distortion == Approx(3).epsilon(1e-12));
  CHECK(q.min_singular == Approx(1).epsilon(1e-12));
  CHECK(q.max_singular == Approx(3).epsilon(1e-12));
  CHECK(q.area_ratio == Approx(3).epsilon(1e-12));
  CHECK(q.min_angle == Approx(std::atan(1.0 / 3) * 180 / kPi).epsilon(1e-12));
  // Vertex 2 pushed across the diagonal's far side folds the first triangle.
  Points2 folded = V;
  folded.row(2) << -0.5, -0.2;
  q = frame_quality(V, folded, F);
  CHECK(q.inverted >= 1);
  CHECK(std::isinf(q.max_distortion));
  CHECK(q.area_ratio < 1);
}

TEST_CASE("frame quality: bad input throws", "[interpolation]") {
  Points2 V;
  Triangles F;
  square(V, F);
  CHECK_THROWS_AS(frame_quality(V, V.topRows(3), F), InvalidInput);
  CHECK_THROWS_AS(frame_quality(V, V, Triangles(0, 3)), InvalidInput);
  F(1, 2) = 4;
  CHECK_THROWS_AS(frame_quality(V, V, F), InvalidInput);
}
