// SPDX-License-Identifier: GPL-3.0-or-later
// KeyframeMesh: pairs out of K shapes and back.
#include "core/triangulation/keyframe_mesh.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "core/triangulation/keyframe_helpers.h"

TEST_CASE("KeyframeMesh: pair() and from_pair() keep triangles, loops and shapes", "[keyframe]") {
  const morphkit::KeyframeMesh k = morphkit::test::triangle_sequence();
  const morphkit::CompatibleMesh p = k.pair(2, 1);
  CHECK(p.source == k.shapes[2]);
  CHECK(p.target == k.shapes[1]);
  CHECK(p.triangles == k.triangles);
  CHECK(p.boundary == k.boundary);
  CHECK(p.num_input_vertices == 3);
  const morphkit::KeyframeMesh back = morphkit::KeyframeMesh::from_pair(p);
  REQUIRE(back.shapes.size() == 2);
  CHECK(back.shapes[0] == k.shapes[2]);
  CHECK(back.shapes[1] == k.shapes[1]);
  CHECK(back.triangles == k.triangles);
  CHECK_THROWS_AS(k.pair(0, 3), morphkit::InvalidInput);
  CHECK_THROWS_AS(k.pair(-1, 0), morphkit::InvalidInput);
}
