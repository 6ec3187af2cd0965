// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/vertex_components.h"

#include <catch2/catch.hpp>
#include <vector>

#include "core/errors.h"

namespace {

using morphkit::Triangles;
using morphkit::vertex_components;

TEST_CASE("vertex_components: components numbered by their smallest vertex") {
  Triangles F(3, 3);
  F << 5, 1, 6, 0, 2, 3, 3, 4, 2;  // {1, 5, 6} and {0, 2, 3, 4}; vertex 7 unused
  int count = 0;
  CHECK(vertex_components(F, 8, &count) == std::vector<int>{0, 1, 0, 0, 0, 1, 1, 2});
  CHECK(count == 3);
}

TEST_CASE("vertex_components: triangles sharing one vertex join") {
  Triangles F(2, 3);
  F << 0, 1, 2, 2, 3, 4;
  int count = 0;
  CHECK(vertex_components(F, 5, &count) == std::vector<int>(5, 0));
  CHECK(count == 1);
}

TEST_CASE("vertex_components: an index out of range throws") {
  Triangles F(1, 3);
  F << 0, 1, 3;
  CHECK_THROWS_AS(vertex_components(F, 3), morphkit::InvalidInput);
}

}  // namespace
