// SPDX-License-Identifier: GPL-3.0-or-later
// keyframe_overlay(): the common refinement of two triangulations of one square.
#include "core/triangulation/keyframe_overlay.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/triangulation/check_helpers.h"
#include "core/triangulation/check_keyframe_mesh.h"

namespace {

using morphkit::CompatibleMesh;
using morphkit::KeyframeMesh;
using morphkit::Points2;
using morphkit::Triangles;

// The square (0,0) (2,0) (2,2) (0,2) split by one diagonal, mapped onto `target`.
CompatibleMesh square_pair(bool diagonal_02, const Points2& target) {
  CompatibleMesh m;
  m.source = morphkit::test::polygon({0, 0, 2, 0, 2, 2, 0, 2});
  m.target = target;
  m.triangles.resize(2, 3);
  if (diagonal_02) {
    m.triangles << 0, 1, 2, 0, 2, 3;
  } else {
    m.triangles << 0, 1, 3, 1, 2, 3;
  }
  m.boundary = {0, 1, 2, 3};
  m.num_input_vertices = 4;
  return m;
}

}  // namespace

TEST_CASE("keyframe_overlay: two diagonals of a square cross at one shared Steiner point",
          "[keyframe][overlay]") {
  // Shape 1 needs diagonal 1-3 (vertex 3 pushed in), shape 2 needs 0-2 (vertex 2 pushed in).
  const Points2 q1 = morphkit::test::polygon({0, 0, 2, 0, 2, 2, 1.5, 0.5});
  const Points2 q2 = morphkit::test::polygon({0, 0, 2, 0, 0.5, 0.5, 0, 2});
  morphkit::KeyframeOverlayStats stats;
  const KeyframeMesh mesh =
      morphkit::keyframe_overlay({square_pair(false, q1), square_pair(true, q2)}, &stats);
  CHECK(stats.crossings == 1);
  CHECK(stats.pair_steiner == 0);
  CHECK(stats.centre_points == 0);
  REQUIRE(mesh.shapes.size() == 3);
  REQUIRE(mesh.shapes[0].rows() == 5);
  CHECK(mesh.triangles.rows() == 4);
  CHECK(mesh.shapes[0].row(4) == Eigen::RowVector2d(1, 1));
  // The crossing halves diagonal 1-3 of mesh 1: its image is the midpoint of (2,0) and
  // (1.5,0.5) in q1 ...
  CHECK(mesh.shapes[1](4, 0) == Approx(1.75));
  CHECK(mesh.shapes[1](4, 1) == Approx(0.25));
  // ... and diagonal 0-2 of mesh 2: the midpoint of (0,0) and (0.5,0.5) in q2.
  CHECK(mesh.shapes[2](4, 0) == Approx(0.25));
  CHECK(mesh.shapes[2](4, 1) == Approx(0.25));
  const auto validity = morphkit::check_keyframe_mesh(mesh);
  INFO(validity.problem);
  CHECK(validity.ok);
}

TEST_CASE("keyframe_overlay: refuses meshes of different first polygons", "[keyframe][overlay]") {
  const Points2 q = morphkit::test::polygon({0, 0, 2, 0, 2, 2, 0, 2});
  CompatibleMesh other = square_pair(true, q);
  other.source(2, 0) = 3.0;
  CHECK_THROWS_AS(morphkit::keyframe_overlay({square_pair(true, q), other}),
                  morphkit::InvalidInput);
  CHECK_THROWS_AS(morphkit::keyframe_overlay({}), morphkit::InvalidInput);
}
