// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/mesh_quality.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/triangulation/check_helpers.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

using Catch::Detail::Approx;
using morphkit::angle_stats;
using morphkit::CompatibleMesh;
using morphkit::mesh_quality;
using morphkit::Points2;
using morphkit::Triangles;
using morphkit::test::polygon;

Triangles one_triangle() {
  Triangles F(1, 3);
  F << 0, 1, 2;
  return F;
}

CompatibleMesh fan_mesh() {
  CompatibleMesh m;
  m.source = polygon({0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5});
  m.target = m.source;
  m.triangles.resize(4, 3);
  m.triangles << 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4;
  m.boundary = {0, 1, 2, 3};
  m.num_input_vertices = 4;
  return m;
}

}  // namespace

TEST_CASE("angle_stats: an equilateral triangle") {
  const Points2 V = polygon({0, 0, 1, 0, 0.5, std::sqrt(3.0) / 2});
  const auto s = angle_stats(V, one_triangle());
  CHECK(s.min_angle == Approx(60.0).epsilon(1e-12));
  CHECK(s.mean_angle == Approx(60.0).epsilon(1e-12));
  CHECK(s.pct_le_10 == 0.0);
  CHECK(s.pct_le_15 == 0.0);
  CHECK(s.pct_le_20 == 0.0);
}

TEST_CASE("angle_stats: right triangles") {
  const auto s = angle_stats(polygon({0, 0, 4, 0, 0, 3}), one_triangle());
  CHECK(s.min_angle == Approx(std::atan2(3.0, 4.0) * 180.0 / kPi).epsilon(1e-12));
  CHECK(s.min_angle == Approx(36.8698976458).epsilon(1e-10));
  CHECK(s.mean_angle == Approx(60.0).epsilon(1e-12));
  const auto iso = angle_stats(polygon({0, 0, 1, 0, 0, 1}), one_triangle());
  CHECK(iso.min_angle == Approx(45.0).epsilon(1e-12));
}

TEST_CASE("angle_stats: thin triangles and the thresholds") {
  // Base angles atan(0.1) = 5.71 degrees: two of three angles at or below 10, 15 and 20.
  const auto thin = angle_stats(polygon({0, 0, 1, 0, 0.5, 0.05}), one_triangle());
  CHECK(thin.min_angle == Approx(std::atan(0.1) * 180.0 / kPi).epsilon(1e-12));
  CHECK(thin.pct_le_10 == Approx(200.0 / 3.0));
  CHECK(thin.pct_le_20 == Approx(200.0 / 3.0));
  // A sliver keeps its tiny angle accurately (no acos cancellation).
  const auto sliver = angle_stats(polygon({0, 0, 1, 0, 0.5, 1e-9}), one_triangle());
  CHECK(sliver.min_angle == Approx(std::atan(2e-9) * 180.0 / kPi).epsilon(1e-9));
  // An isosceles triangle with apex angle exactly 10 degrees counts as "at or below 10".
  const double half = 5.0 * kPi / 180.0;
  const auto ten = angle_stats(
      polygon({0, 0, 2 * std::sin(half), 0, std::sin(half), std::cos(half)}), one_triangle());
  CHECK(ten.min_angle == Approx(10.0).epsilon(1e-9));
  CHECK(ten.pct_le_10 == Approx(100.0 / 3.0));
  CHECK(ten.pct_le_15 == Approx(100.0 / 3.0));
  // Base angles of exactly 15 degrees (apex 150): at or below 15 but not 10.
  const double b = 15.0 * kPi / 180.0;
  const auto fifteen = angle_stats(polygon({0, 0, 2, 0, 1, std::tan(b)}), one_triangle());
  CHECK(fifteen.pct_le_10 == 0.0);
  CHECK(fifteen.pct_le_15 == Approx(200.0 / 3.0));
}

TEST_CASE("angle_stats: empty and malformed input") {
  const auto e = angle_stats(polygon({0, 0, 1, 0, 0, 1}), Triangles(0, 3));
  CHECK(e.min_angle == 0.0);
  CHECK(e.mean_angle == 0.0);
  Triangles F(1, 3);
  F << 0, 1, 3;
  CHECK_THROWS_AS(angle_stats(polygon({0, 0, 1, 0, 0, 1}), F), morphkit::InvalidInput);
}

TEST_CASE("mesh_quality: counts and zero deformation for identical meshes") {
  const auto q = mesh_quality(fan_mesh());
  CHECK(q.vertices == 5);
  CHECK(q.steiner_points == 1);
  CHECK(q.triangles == 4);
  CHECK(q.mean_edge_deformation == 0.0);
  CHECK(q.source.min_angle == Approx(45.0));
  CHECK(q.target.min_angle == Approx(45.0));
  CHECK(q.source.pct_le_20 == 0.0);
}

TEST_CASE("mesh_quality: a uniformly scaled target deforms every edge by |1 - s|") {
  for (double s : {2.0, 0.5, 1e-3, 1e3}) {
    CompatibleMesh m = fan_mesh();
    m.target = s * m.source;
    const auto q = mesh_quality(m);
    CHECK(q.mean_edge_deformation == Approx(std::abs(1.0 - s)).epsilon(1e-12));
    CHECK(q.target.min_angle == Approx(q.source.min_angle).epsilon(1e-12));
  }
}

TEST_CASE("mesh_quality: edge deformation of a stretched right triangle (thesis eq. 3.7)") {
  CompatibleMesh m;
  m.source = polygon({0, 0, 1, 0, 0, 1});
  m.target = polygon({0, 0, 2, 0, 0, 1});  // x stretched by 2
  m.triangles = one_triangle();
  m.boundary = {0, 1, 2};
  m.num_input_vertices = 3;
  // Edges: 1 -> 2 (ratio 1), sqrt 2 -> sqrt 5 (ratio sqrt(5/2) - 1), 1 -> 1 (ratio 0).
  const double expected = (1.0 + (std::sqrt(2.5) - 1.0) + 0.0) / 3.0;
  CHECK(mesh_quality(m).mean_edge_deformation == Approx(expected).epsilon(1e-12));
}

TEST_CASE("mesh_quality: malformed meshes throw InvalidInput") {
  CompatibleMesh m = fan_mesh();
  m.target.conservativeResize(4, 2);
  CHECK_THROWS_AS(mesh_quality(m), morphkit::InvalidInput);
  CompatibleMesh d = fan_mesh();
  d.source.row(4) = d.source.row(0);  // zero-length source edge 0-4
  CHECK_THROWS_AS(mesh_quality(d), morphkit::InvalidInput);
}
