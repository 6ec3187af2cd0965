// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/loop_domain.h"

#include <catch2/catch.hpp>

#include "core/triangulation/holes_helpers.h"

namespace {

using morphkit::LoopDomain;
using morphkit::Points2;
using morphkit::Vec2;

// Square [0, 10]^2 (vertices 0..3, counter-clockwise) with the hole [4, 6]^2 (4..7, clockwise).
LoopDomain square_with_hole() {
  Points2 V(8, 2);
  V.topRows(4) = morphkit::test::square_loop(0, 0, 10, 10);
  V.bottomRows(4) = morphkit::test::square_loop(4, 4, 6, 6, true);
  return LoopDomain(V, {{0, 1, 2, 3}, {4, 5, 6, 7}});
}

TEST_CASE("LoopDomain: clear segments stay inside and touch nothing") {
  const LoopDomain D = square_with_hole();
  // Hole vertex 4 is its top-left corner (the clockwise loop runs 4 -> 5 = (6, 6)).
  CHECK(D.point(4) == Vec2(4, 6));
  CHECK(D.clear(D.point(4), 4, D.point(3), 3));        // to the outer corner (0, 10)
  CHECK_FALSE(D.clear(D.point(4), 4, D.point(1), 1));  // to (10, 0): through the hole
  CHECK_FALSE(D.clear(D.point(0), 0, D.point(1), 1));  // along the outer edge
  CHECK(D.clear(Vec2(1, 1), -1, Vec2(9, 1), -1));
  CHECK_FALSE(D.clear(Vec2(1, 5), -1, Vec2(9, 5), -1));  // crosses the hole
  CHECK_FALSE(D.clear(Vec2(1, 4), -1, Vec2(9, 4), -1));  // runs along the hole's bottom edge
  CHECK_FALSE(D.clear(D.point(4), 4, Vec2(5, 5), -1));   // into the hole
  CHECK(D.clear(D.point(4), 4, Vec2(3, 5), -1));         // leaves into the domain
  CHECK_FALSE(D.clear(D.point(4), 4, Vec2(5, 6), -1));   // along the hole's edge
}

TEST_CASE("LoopDomain: walls block later segments, touching included") {
  LoopDomain D = square_with_hole();
  Points2 bend(1, 2);
  bend << 2, 2;
  D.add_wall_path(7, bend, 0);  // from the hole corner (4, 4) through (2, 2) to (0, 0)
  CHECK(D.points().rows() == 9);
  REQUIRE(D.walls().size() == 2);
  CHECK_FALSE(D.clear(Vec2(1, 3), -1, Vec2(3, 1), -1));  // crosses the wall 7-(2,2)-0
  CHECK_FALSE(D.clear(Vec2(2, 2), -1, Vec2(3, 1), -1));  // starts on it
  CHECK(D.clear(Vec2(1, 3), -1, Vec2(1, 8), -1));
  CHECK(D.clear(D.point(6), 6, D.point(1), 1));
}

}  // namespace
