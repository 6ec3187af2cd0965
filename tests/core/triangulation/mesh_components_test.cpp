// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/mesh_components.h"

#include <catch2/catch.hpp>
#include <vector>

#include "core/triangulation/compatible_triangulation_of_parts.h"
#include "core/triangulation/holes_helpers.h"

namespace {

using morphkit::CompatibleMesh;
using morphkit::mesh_components;
using morphkit::PolygonWithHoles;
using morphkit::test::square_loop;

TEST_CASE("mesh_components: a disk with holes is one part, the outer loop first") {
  const PolygonWithHoles P{square_loop(0, 0, 10, 10),
                           {square_loop(1, 1, 3, 3, true), square_loop(5, 5, 8, 8, true)}};
  const CompatibleMesh m = morphkit::compatible_triangulation_with_holes(P, P);
  const auto parts = mesh_components(m);
  REQUIRE(parts.size() == 1);
  CHECK(parts[0].outer == 0);
  CHECK(parts[0].holes == std::vector<int>{1, 2});
}

TEST_CASE("mesh_components: three parts, the middle one with a hole") {
  const std::vector<PolygonWithHoles> P{{square_loop(0, 0, 1, 1), {}},
                                        {square_loop(2, 0, 5, 3), {square_loop(3, 1, 4, 2, true)}},
                                        {square_loop(6, 0, 7, 1), {}}};
  const CompatibleMesh m = morphkit::compatible_triangulation_of_parts(P, P);
  const auto parts = mesh_components(m);
  REQUIRE(parts.size() == 3);
  CHECK(parts[0].outer == 0);
  CHECK(parts[1].outer == 1);
  CHECK(parts[1].holes == std::vector<int>{2});
  CHECK(parts[2].outer == 3);
  CHECK(parts[2].holes.empty());
}

}  // namespace
