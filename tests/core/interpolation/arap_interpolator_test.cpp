// SPDX-License-Identifier: GPL-3.0-or-later
// ArapInterpolator: exact end frames, rigid rotations stay rigid, and the thesis's hard cases
// (bar bent through 270 degrees, spiral to stick, human to airplane) without inverted triangles.
#include "core/interpolation/arap_interpolator.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/interpolation/frame_quality.h"
#include "core/interpolation/interpolation_cases.h"
#include "support/test_polygons.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

using morphkit::ArapInterpolator;
using morphkit::ArapOptions;
using morphkit::CompatibleMesh;
using morphkit::frame_quality;
using morphkit::InterpolationMethod;
using morphkit::Points2;
using morphkit::RotationMethod;

double relative_error(const Points2& a, const Points2& b) { return (a - b).norm() / b.norm(); }

// Plain eq. 4.10 (no untangling), so that what the rotations alone achieve is tested.
ArapOptions rotation(RotationMethod method) {
  ArapOptions o;
  o.rotation.method = method;
  o.untangle_rounds = 0;
  return o;
}

// Largest number of inverted triangles over t = 0, 1/steps, ..., 1.
int most_inverted(const CompatibleMesh& mesh, const ArapOptions& options, int steps) {
  const ArapInterpolator arap(mesh, options);
  int worst = 0;
  Points2 frame;
  for (int i = 0; i <= steps; ++i) {
    arap.evaluate(static_cast<double>(i) / steps, frame);
    worst = std::max(worst, frame_quality(mesh.source, frame, mesh.triangles).inverted);
  }
  return worst;
}

CompatibleMesh rigidly_turned(double degrees, std::uint64_t seed) {
  const Points2 P = morphkit::test::random_star(40, seed);
  return morphkit::test::triangulated(P, morphkit::test::transformed(P, degrees, 1.0, 3.0, -2.0));
}

}  // namespace

TEST_CASE("ArapInterpolator: exact at t = 0 and t = 1, and the solve reproduces both") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Points2 P = morphkit::test::random_polygon(30, seed);
    const Points2 Q = morphkit::test::random_polygon(30, seed + 100);
    CompatibleMesh mesh;
    try {
      mesh = morphkit::test::triangulated(P, Q);
    } catch (const morphkit::InvalidInput&) {
      continue;  // a pair with opposite orientations or the like: not this test's concern
    }
    for (int anchor : {-1, 3}) {
      ArapOptions o;
      o.anchor = anchor;
      const ArapInterpolator arap(mesh, o);
      CHECK(arap.evaluate(0.0) == mesh.source);
      CHECK(arap.evaluate(1.0) == mesh.target);
      // Random pairs have slivers, so the normal matrix is ill-conditioned: looser here, 1e-9 on
      // the well-shaped bar below.
      CHECK(relative_error(arap.evaluate(1e-13), mesh.source) < 1e-6);
      CHECK(relative_error(arap.evaluate(1.0 - 1e-13), mesh.target) < 1e-6);
    }
  }
}

TEST_CASE("ArapInterpolator: rigid rotations by 90, 179, 181, 200 and 270 degrees stay rigid") {
  for (double degrees : {90.0, 179.0, 181.0, 200.0, 270.0}) {
    const CompatibleMesh mesh = rigidly_turned(degrees, 7);
    for (bool turn : {false, true}) {
      ArapOptions o;
      if (turn) o.rotation.turn_deg = degrees;
      const ArapInterpolator arap(mesh, o);
      // Without --turn the shape turns the shorter way (181 -> -179, 270 -> -90).
      const double total = turn || degrees < 180 ? degrees : degrees - 360;
      for (int i = 0; i <= 20; ++i) {
        const double t = i / 20.0;
        const Points2 V = arap.evaluate(t);
        const auto q = frame_quality(mesh.source, V, mesh.triangles);
        INFO(degrees << " degrees, turn " << turn << ", t = " << t);
        CHECK(q.inverted == 0);
        CHECK(std::abs(q.min_singular - 1) < 1e-6);
        CHECK(std::abs(q.max_singular - 1) < 1e-6);
        const Eigen::RowVector2d e0 = mesh.source.row(1) - mesh.source.row(0);
        const Eigen::RowVector2d e = V.row(1) - V.row(0);
        const double turned = std::atan2(e0.x() * e.y() - e0.y() * e.x(), e0.dot(e));
        const double want = std::remainder(t * total * kPi / 180, 2 * kPi);
        CHECK(std::abs(std::remainder(turned - want, 2 * kPi)) < 1e-6);
      }
    }
  }
}

TEST_CASE("ArapInterpolator: a bar bent through 270 degrees, bfs without inversions, naive with") {
  const auto [P, Q] = morphkit::test::bent_bar(30, 270);
  const CompatibleMesh mesh = morphkit::test::triangulated(P, Q);
  CHECK(most_inverted(mesh, rotation(RotationMethod::bfs), 200) == 0);
  CHECK(most_inverted(mesh, rotation(RotationMethod::propagate), 50) == 0);
  CHECK(most_inverted(mesh, rotation(RotationMethod::naive), 50) > 0);
  const ArapInterpolator arap(mesh, rotation(RotationMethod::bfs));
  CHECK(arap.rotation_assignment().angles.maxCoeff() > 4.0);
  // No thin triangle here and every jump below pi: propagate finds the same angles.
  const ArapInterpolator propagated(mesh, rotation(RotationMethod::propagate));
  CHECK(arap.rotation_assignment().largest_jump < 3.14159265358979323846);
  CHECK(propagated.rotation_assignment().angles ==
        arap.rotation_assignment().angles);  // the far end turns by ~270 degrees
  CHECK(arap.evaluate(1.0) == mesh.target);
  CHECK(relative_error(arap.evaluate(1.0 - 1e-13), mesh.target) < 1e-9);
  CHECK(relative_error(arap.evaluate(1e-13), mesh.source) < 1e-9);
}

TEST_CASE("ArapInterpolator: a bar of long thin triangles bent through 270 degrees, bfs alone") {
  // 150 samples a side: every triangle's smallest angle is below the 5-degree thin threshold.
  const auto [P, Q] = morphkit::test::bent_bar(150, 270);
  const CompatibleMesh mesh = morphkit::test::triangulated(P, Q);
  const ArapInterpolator arap(mesh, rotation(RotationMethod::bfs));
  CHECK(arap.rotation_assignment().largest_jump < 1.0);
  CHECK(most_inverted(mesh, rotation(RotationMethod::bfs), 100) == 0);
}

TEST_CASE("ArapInterpolator: spiral to stick and human to airplane, bfs without inversions") {
  for (const char* name : {"spiral_vs_stick", "human_vs_airplane"}) {
    INFO(name);
    const CompatibleMesh mesh = morphkit::test::corpus_mesh(name);
    CHECK(most_inverted(mesh, rotation(RotationMethod::bfs), 200) == 0);
  }
}

TEST_CASE("ArapInterpolator: linear method and anchor vertex move on straight lines") {
  const auto [P, Q] = morphkit::test::bent_bar(12, 120);
  const CompatibleMesh mesh = morphkit::test::triangulated(P, Q);
  ArapOptions o;
  o.method = InterpolationMethod::linear;
  CHECK(relative_error(ArapInterpolator(mesh, o).evaluate(0.25), 0.75 * P + 0.25 * Q) < 1e-15);
  CHECK(ArapInterpolator(mesh, o).rotations(0.5).isZero());
  ArapOptions a;
  a.anchor = 5;
  const Points2 V = morphkit::arap_interpolate(mesh, 0.4, a);
  CHECK((V.row(5) - (0.6 * P.row(5) + 0.4 * Q.row(5))).norm() < 1e-12);
}

TEST_CASE("ArapInterpolator: rejects flipped triangles, bad sizes, t outside [0, 1], bad anchor") {
  const auto [P, Q] = morphkit::test::bent_bar(6, 90);
  CompatibleMesh mesh = morphkit::test::triangulated(P, Q);
  const ArapInterpolator arap(mesh);
  CHECK_THROWS_AS(arap.evaluate(1.5), morphkit::InvalidInput);
  CHECK_THROWS_AS(arap.evaluate(-0.1), morphkit::InvalidInput);
  CHECK_THROWS_AS(arap.evaluate(std::nan("")), morphkit::InvalidInput);
  ArapOptions o;
  o.anchor = static_cast<int>(P.rows());
  CHECK_THROWS_AS(ArapInterpolator(mesh, o), morphkit::InvalidInput);
  CompatibleMesh flipped = mesh;
  flipped.triangles.row(0) = mesh.triangles.row(0).reverse().eval();
  CHECK_THROWS_AS(ArapInterpolator(flipped), morphkit::InvalidInput);
  CompatibleMesh short_target = mesh;
  short_target.target.conservativeResize(mesh.target.rows() - 1, 2);
  CHECK_THROWS_AS(ArapInterpolator(short_target), morphkit::InvalidInput);
}

#include "core/geometry/count_inverted_triangles.h"
#include "core/triangulation/compatible_triangulation_of_parts.h"

namespace {

// Two parts: a square that turns by 90 degrees about its centre and a square that only moves.
CompatibleMesh two_moving_squares() {
  Points2 a(4, 2), b(4, 2);
  a << 0, 0, 2, 0, 2, 2, 0, 2;
  b << 4, 0, 6, 0, 6, 2, 4, 2;
  Points2 a_turned(4, 2), b_moved = b;
  a_turned << 2, 0, 2, 2, 0, 2, 0, 0;  // a's corners rotated by 90 degrees about (1, 1)
  b_moved.col(0).array() += 3.0;
  b_moved.col(1).array() += 1.0;
  return morphkit::compatible_triangulation_of_parts({{a, {}}, {b, {}}},
                                                     {{a_turned, {}}, {b_moved, {}}});
}

TEST_CASE("ArapInterpolator: parts move as separate components, each with its own translation") {
  const CompatibleMesh mesh = two_moving_squares();
  for (const int anchor : {-1, 0}) {
    ArapOptions options;
    options.anchor = anchor;
    const ArapInterpolator arap(mesh, options);
    for (const double t : {0.25, 0.5, 0.75}) {
      const Points2 V = arap.evaluate(t);
      CHECK(morphkit::count_inverted_triangles(V, mesh.triangles) == 0);
      // The moving square translates rigidly along the straight line.
      for (int v = 4; v < 8; ++v) {
        const Eigen::RowVector2d straight = (1 - t) * mesh.source.row(v) + t * mesh.target.row(v);
        CHECK((V.row(v) - straight).norm() < 1e-9);
      }
      // The turning square keeps its size, and without an anchor its centre (1, 1).
      const Eigen::RowVector2d centre = 0.25 * V.topRows(4).colwise().sum();
      if (anchor < 0) CHECK((centre - Eigen::RowVector2d(1, 1)).norm() < 1e-9);
      if (anchor == 0)
        CHECK((V.row(0) - (1 - t) * mesh.source.row(0) - t * mesh.target.row(0)).norm() < 1e-12);
      CHECK((V.row(0) - V.row(2)).norm() == Approx(std::sqrt(8.0)));
    }
  }
}

}  // namespace
