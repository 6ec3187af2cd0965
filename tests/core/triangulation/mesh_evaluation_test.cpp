// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/mesh_evaluation.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "core/errors.h"

namespace {

using morphkit::CompatibleMesh;
using morphkit::evaluate_mesh;

// The unit square split by its diagonal; the target is the same square scaled by `s` in x.
CompatibleMesh square(double s) {
  CompatibleMesh m;
  m.source.resize(4, 2);
  m.source << 0, 0, 1, 0, 1, 1, 0, 1;
  m.target = m.source;
  m.target.col(0) *= s;
  m.triangles.resize(2, 3);
  m.triangles << 0, 1, 2, 0, 2, 3;
  m.boundary = {0, 1, 2, 3};
  m.num_input_vertices = 4;
  return m;
}

TEST_CASE("mesh_evaluation: identical meshes have no deformation") {
  const auto e = evaluate_mesh(square(1.0));
  CHECK(e.vertices == 4);
  CHECK(e.steiner_points == 0);
  CHECK(e.triangles == 2);
  CHECK(e.source.angles.min_angle == Approx(45.0));
  CHECK(e.source.corner_limit == Approx(90.0));
  CHECK(e.edge_deformation_stats.mean == 0.0);
  CHECK(e.area_ratio.mean == Approx(1.0));
  CHECK(e.angle_change.max == Approx(0.0).margin(1e-12));
  CHECK(std::accumulate(e.edge_deformation_stats.counts.begin(),
                        e.edge_deformation_stats.counts.end(), 0) == 2);
}

TEST_CASE("mesh_evaluation: E follows thesis eqs. 3.7-3.8") {
  const auto e = evaluate_mesh(square(2.0));
  // Triangle 0-1-2: edges 0-1 (1 -> 2), 1-2 (1 -> 1), 2-0 (sqrt 2 -> sqrt 5).
  const double expected = (1.0 + 0.0 + (std::sqrt(5.0) - std::sqrt(2.0)) / std::sqrt(2.0)) / 3.0;
  REQUIRE(e.edge_deformation.size() == 2);
  CHECK(e.edge_deformation[0] == Approx(expected));
  CHECK(e.edge_deformation_stats.p50 == Approx(expected));
  CHECK(e.area_ratio.max == Approx(1.0));  // uniform stretch: ratios normalised to 1
  CHECK(e.target.corner_limit == Approx(90.0));
}

TEST_CASE("mesh_evaluation: out-of-range options and indices throw InvalidInput") {
  morphkit::MeshEvaluationOptions o;
  o.histogram_bins = 0;
  CHECK_THROWS_AS(evaluate_mesh(square(1.0), o), morphkit::InvalidInput);
  CompatibleMesh m = square(1.0);
  m.triangles(0, 0) = 7;
  CHECK_THROWS_AS(evaluate_mesh(m), morphkit::InvalidInput);
}

}  // namespace

TEST_CASE("mesh_evaluation: size grading is the 95th percentile of adjacent area ratios") {
  REQUIRE(evaluate_mesh(square(3.0)).source.adjacent_area_ratio_p95 == 1.0);
  // The unit square around an interior point (0.25, 0.5): triangle areas 0.25 (bottom), 0.375
  // (right), 0.25 (top), 0.125 (left); ratios on the four interior edges 2, 1.5, 1.5, 2.
  CompatibleMesh m;
  m.source.resize(5, 2);
  m.source << 0, 0, 1, 0, 1, 1, 0, 1, 0.25, 0.5;
  m.target = m.source;
  m.target(4, 0) = 0.5;  // the target's point in the middle: every ratio 1
  m.triangles.resize(4, 3);
  m.triangles << 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4;
  m.boundary = {0, 1, 2, 3};
  m.num_input_vertices = 4;
  const auto e = evaluate_mesh(m);
  REQUIRE(e.source.adjacent_area_ratio_p95 == Approx(2.0));
  REQUIRE(e.target.adjacent_area_ratio_p95 == Approx(1.0));
  REQUIRE(e.source.angles.degenerate_triangles == 0);
}
