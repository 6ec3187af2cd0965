// SPDX-License-Identifier: GPL-3.0-or-later
// assign_rotations() on synthetic angle fields, where the consistent answer is known.
#include "core/interpolation/rotation_assignment.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"

using Catch::Detail::Approx;

namespace {

constexpr double kPi = 3.14159265358979323846;

using morphkit::assign_rotations;
using morphkit::RotationAssignment;
using morphkit::RotationAssignmentOptions;
using morphkit::RotationMethod;
using morphkit::Triangles;

double naive(double angle) { return std::atan2(std::sin(angle), std::cos(angle)); }

// n by n quads, each split in two; triangle 2 (i + n j) and 2 (i + n j) + 1 lie in quad (i, j).
Triangles grid(int n) {
  Triangles F(2 * n * n, 3);
  const auto v = [n](int i, int j) { return i + (n + 1) * j; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int q = 2 * (i + n * j);
      F.row(q) << v(i, j), v(i + 1, j), v(i + 1, j + 1);
      F.row(q + 1) << v(i, j), v(i + 1, j + 1), v(i, j + 1);
    }
  }
  return F;
}

// 8 triangles around a centre vertex 8: triangle i = (8, i, i + 1 mod 8), a cycle of neighbours.
Triangles wheel() {
  Triangles F(8, 3);
  for (int i = 0; i < 8; ++i) F.row(i) << 8, i, (i + 1) % 8;
  return F;
}

RotationAssignmentOptions with(RotationMethod method) {
  RotationAssignmentOptions o;
  o.method = method;
  return o;
}

}  // namespace

TEST_CASE("assign_rotations: naive keeps atan2 angles") {
  const Triangles F = grid(3);
  Eigen::VectorXd beta = Eigen::VectorXd::LinSpaced(F.rows(), -3, 3);
  const Eigen::VectorXd min_angle = Eigen::VectorXd::Constant(F.rows(), 45);
  const RotationAssignment r = assign_rotations(F, beta, min_angle, with(RotationMethod::naive));
  CHECK(r.angles == beta);
  CHECK(r.changed == 0);
  CHECK(r.total_rotation == Approx(beta.cwiseAbs().sum()));
}

TEST_CASE("assign_rotations: propagate and bfs agree where a consistent assignment exists") {
  const Triangles F = grid(8);
  for (double slope : {0.2, 0.45, 0.7}) {
    Eigen::VectorXd truth(F.rows()), beta(F.rows());
    for (int f = 0; f < F.rows(); ++f) {
      const int quad = f / 2, i = quad % 8, j = quad / 8;
      truth[f] = slope * (i + j) + 0.05 * (f % 2);
      beta[f] = naive(truth[f]);
    }
    const Eigen::VectorXd min_angle = Eigen::VectorXd::Constant(F.rows(), 45);
    const RotationAssignment p =
        assign_rotations(F, beta, min_angle, with(RotationMethod::propagate));
    const RotationAssignment b = assign_rotations(F, beta, min_angle, with(RotationMethod::bfs));
    CHECK(p.start_triangle == b.start_triangle);
    CHECK((p.angles - b.angles).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(b.largest_jump < kPi);
    // The consistent answer is the truth up to one whole turn.
    const double shift = b.angles[0] - truth[0];
    CHECK(std::abs(shift / (2 * kPi) - std::round(shift / (2 * kPi))) < 1e-12);
    CHECK((b.angles - truth - Eigen::VectorXd::Constant(F.rows(), shift)).cwiseAbs().maxCoeff() <
          1e-12);
    if (slope * 14 > kPi) CHECK(b.changed > 0);
  }
}

TEST_CASE("assign_rotations: bfs stays consistent when most or all triangles are thin") {
  // A mesh of long thin triangles (the bar of bench_arap) has no reference triangle to spread
  // from: bfs must still enter every thin region next to what it has visited, never a raw atan2.
  const Triangles F = grid(8);
  Eigen::VectorXd truth(F.rows()), beta(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const int quad = f / 2, i = quad % 8, j = quad / 8;
    truth[f] = 0.45 * (i + j);
    beta[f] = naive(truth[f]);
  }
  for (int pattern = 0; pattern < 3; ++pattern) {
    INFO("pattern " << pattern);
    Eigen::VectorXd min_angle(F.rows());
    for (int f = 0; f < F.rows(); ++f) {
      const int quad = f / 2, i = quad % 8;
      const bool thin = pattern == 0 || (pattern == 1 && i % 3 != 0) || (pattern == 2 && f != 5);
      min_angle[f] = thin ? 2 : 45;
    }
    const RotationAssignment b = assign_rotations(F, beta, min_angle, with(RotationMethod::bfs));
    CHECK(b.largest_jump < 1.0);
    const double shift = b.angles[0] - truth[0];
    CHECK((b.angles - truth - Eigen::VectorXd::Constant(F.rows(), shift)).cwiseAbs().maxCoeff() <
          1e-12);
  }
}

TEST_CASE(
    "assign_rotations: bfs turns less than propagate when a long thin triangle is in the way") {
  // Start at triangle 0 (-1.0); triangle 7 is a sliver whose extracted angle (2.0) is within pi of
  // triangle 0 but more than pi from the others (-1.5). Depth first, propagate reaches 6..2 through
  // the sliver and moves them all by a whole turn; bfs never uses the sliver as a reference.
  const Triangles F = wheel();
  Eigen::VectorXd beta = Eigen::VectorXd::Constant(8, -1.5);
  beta[0] = -1.0;
  beta[7] = 2.0;
  Eigen::VectorXd min_angle = Eigen::VectorXd::Constant(8, 40);
  min_angle[7] = 2;
  RotationAssignmentOptions o = with(RotationMethod::propagate);
  o.start_triangle = 0;
  const RotationAssignment p = assign_rotations(F, beta, min_angle, o);
  o.method = RotationMethod::bfs;
  const RotationAssignment b = assign_rotations(F, beta, min_angle, o);
  CHECK(p.changed == 5);
  CHECK(b.total_rotation < p.total_rotation);
  for (int f = 1; f < 7; ++f) CHECK(b.angles[f] == -1.5);
  CHECK(b.angles[7] == 2.0);
}

TEST_CASE("assign_rotations: turn_deg picks the winding of the start triangle") {
  const Triangles F = grid(2);
  const double angle = 200.0 * kPi / 180;
  const Eigen::VectorXd beta = Eigen::VectorXd::Constant(F.rows(), naive(angle));
  const Eigen::VectorXd min_angle = Eigen::VectorXd::Constant(F.rows(), 45);
  RotationAssignmentOptions o;
  const RotationAssignment shorter = assign_rotations(F, beta, min_angle, o);
  CHECK(shorter.angles[0] == Approx(angle - 2 * kPi));  // default: the shorter way, -160 degrees
  o.turn_deg = 200;
  const RotationAssignment longer = assign_rotations(F, beta, min_angle, o);
  for (int f = 0; f < F.rows(); ++f) CHECK(longer.angles[f] == Approx(angle));
  CHECK(longer.changed == F.rows());
  o.turn_deg = -520;
  CHECK(assign_rotations(F, beta, min_angle, o).angles[3] == Approx(angle - 4 * kPi));
}

TEST_CASE("assign_rotations: rejects mismatched sizes and a bad start triangle") {
  const Triangles F = grid(2);
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(F.rows());
  CHECK_THROWS_AS(assign_rotations(F, Eigen::VectorXd::Zero(3), ok), morphkit::InvalidInput);
  RotationAssignmentOptions o;
  o.start_triangle = static_cast<int>(F.rows());
  CHECK_THROWS_AS(assign_rotations(F, ok, ok, o), morphkit::InvalidInput);
  CHECK_THROWS_AS(assign_rotations(Triangles(0, 3), Eigen::VectorXd(), Eigen::VectorXd()),
                  morphkit::InvalidInput);
}
