// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/mesh_loops.h"

#include <catch2/catch.hpp>
#include <vector>

TEST_CASE("mesh_loops: the outer loop first, then each hole in order") {
  morphkit::CompatibleMesh m;
  m.boundary = {0, 1, 2, 3};
  CHECK(morphkit::mesh_loops(m) == std::vector<std::vector<int>>{{0, 1, 2, 3}});
  m.holes = {{7, 6, 5, 4}, {10, 9, 8}};
  CHECK(morphkit::mesh_loops(m) ==
        std::vector<std::vector<int>>{{0, 1, 2, 3}, {7, 6, 5, 4}, {10, 9, 8}});
}
