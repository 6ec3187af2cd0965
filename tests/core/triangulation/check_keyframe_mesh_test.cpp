// SPDX-License-Identifier: GPL-3.0-or-later
// check_keyframe_mesh(): every shape is checked; K = 2 reports exactly what
// check_compatible_mesh() reports.
#include "core/triangulation/check_keyframe_mesh.h"

#include <catch2/catch.hpp>

#include "core/triangulation/keyframe_helpers.h"

using morphkit::test::triangle_sequence;

TEST_CASE("check_keyframe_mesh: valid, and a flipped triangle in the last shape is found",
          "[keyframe]") {
  morphkit::KeyframeMesh k = triangle_sequence();
  CHECK(morphkit::check_keyframe_mesh(k).ok);
  k.shapes[2](1, 0) = -3.0;  // shape 2 mirrored: its triangle has negative area
  const auto v = morphkit::check_keyframe_mesh(k);
  CHECK_FALSE(v.ok);
  CHECK(v.problem.rfind("shapes 0 and 2: triangle 0 has non-positive signed area in target", 0) ==
        0);
  k.shapes[2] = k.shapes[1];
  k.shapes[1].conservativeResize(2, 2);  // a vertex missing in shape 1
  CHECK(morphkit::check_keyframe_mesh(k).problem.rfind("shapes 0 and 1: ", 0) == 0);
}

TEST_CASE("check_keyframe_mesh: K = 2 is check_compatible_mesh(), fewer is refused", "[keyframe]") {
  morphkit::KeyframeMesh k = triangle_sequence();
  k.shapes.pop_back();
  k.shapes[1](1, 0) = -2.0;
  const auto v = morphkit::check_keyframe_mesh(k);
  CHECK(v.problem == morphkit::check_compatible_mesh(k.pair(0, 1)).problem);
  CHECK_FALSE(v.ok);
  k.shapes.pop_back();
  CHECK(morphkit::check_keyframe_mesh(k).problem.find("at least 2 shapes") != std::string::npos);
}
