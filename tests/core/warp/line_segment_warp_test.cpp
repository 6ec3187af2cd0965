// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/warp/line_segment_warp.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/errors.h"

using namespace morphkit;

namespace {

Points2 random_segments(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(0, 128);
  Points2 S(2 * count, 2);
  for (int i = 0; i < 2 * count; ++i) S.row(i) << u(rng), u(rng);
  return S;
}

Points2 moved(const Points2& S, double angle, double scale, double tx, double ty) {
  Points2 M = S;
  const double c = scale * std::cos(angle), s = scale * std::sin(angle);
  for (Eigen::Index i = 0; i < S.rows(); ++i) {
    M.row(i) << c * S(i, 0) - s * S(i, 1) + tx, s * S(i, 0) + c * S(i, 1) + ty;
  }
  return M;
}

}  // namespace

TEST_CASE("line segment warp: unmoved segments give the identity", "[warp]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-20, 150);
  for (int trial = 0; trial < 20; ++trial) {
    const Points2 S = random_segments(rng, 1 + trial % 6);
    const LineSegmentWarp warp(S, S);
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector2d x(u(rng), u(rng));
      CHECK((warp.map(x) - x).norm() < 1e-9);
    }
  }
}

TEST_CASE("line segment warp: a rigid motion of every segment moves every point by it", "[warp]") {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-20, 150);
  const double motions[][4] = {
      {0, 1, 7.5, -3.25}, {0.7, 1, 0, 0}, {-2.1, 1, 10, 20}, {3.0, 1, -40, 5}};
  for (const auto& m : motions) {
    const Points2 S = random_segments(rng, 4);
    const LineSegmentWarp warp(S, moved(S, m[0], m[1], m[2], m[3]));
    for (int k = 0; k < 100; ++k) {
      Points2 x(1, 2);
      x << u(rng), u(rng);
      const Eigen::Vector2d expected = moved(x, m[0], m[1], m[2], m[3]).row(0).transpose();
      CHECK((warp.map(x.row(0).transpose()) - expected).norm() < 1e-9);
    }
  }
}

TEST_CASE("line segment warp: a scaling is not reproduced (distances across a line are kept)",
          "[warp]") {
  Points2 from(2, 2), to(2, 2);
  from << 0, 0, 10, 0;
  to << 0, 0, 20, 0;  // twice as long
  const LineSegmentWarp warp(from, to);
  CHECK((warp.map({5, 3}) - Eigen::Vector2d(10, 3)).norm() < 1e-9);  // v = 3 px, not 6
}

TEST_CASE("line segment warp: a single pair maps its own end points onto the other pair",
          "[warp]") {
  Points2 from(2, 2), to(2, 2);
  from << 10, 10, 50, 20;
  to << 30, 40, 20, 90;
  const LineSegmentWarp warp(from, to);
  CHECK((warp.map({10, 10}) - Eigen::Vector2d(30, 40)).norm() < 1e-9);
  CHECK((warp.map({50, 20}) - Eigen::Vector2d(20, 90)).norm() < 1e-9);
}

TEST_CASE("line segment warp: zero-length segments, odd or mismatched counts are rejected",
          "[warp]") {
  Points2 good(2, 2), zero(2, 2), four(4, 2), odd(3, 2);
  good << 0, 0, 10, 0;
  zero << 5, 5, 5, 5;
  four << 0, 0, 10, 0, 0, 5, 10, 5;
  odd << 0, 0, 1, 1, 2, 2;
  CHECK_THROWS_AS(LineSegmentWarp(good, zero), InvalidInput);
  CHECK_THROWS_WITH(LineSegmentWarp(zero, good), Catch::Contains("zero length"));
  CHECK_THROWS_WITH(LineSegmentWarp(good, four), Catch::Contains("counts must match"));
  CHECK_THROWS_AS(LineSegmentWarp(odd, odd), InvalidInput);
  CHECK_THROWS_AS(LineSegmentWarp(good, good, {0, 2, 0.5}), InvalidInput);
}
