// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/clearly_positive.h"

#include <catch2/catch.hpp>

using namespace morphkit;

TEST_CASE("clearly_positive: counter-clockwise with a margin, at any scale", "[geometry]") {
  for (const double s : {1e-6, 1.0, 1e6}) {
    CHECK(clearly_positive(s * Vec2(0, 0), s * Vec2(1, 0), s * Vec2(0, 1)));
    CHECK_FALSE(clearly_positive(s * Vec2(0, 0), s * Vec2(0, 1), s * Vec2(1, 0)));  // clockwise
    CHECK_FALSE(clearly_positive(s * Vec2(0, 0), s * Vec2(1, 0), s * Vec2(2, 0)));  // collinear
    // Height 1e-13 of the longest edge: positive in exact arithmetic, not clearly so.
    CHECK_FALSE(clearly_positive(s * Vec2(0, 0), s * Vec2(1, 0), s * Vec2(0.5, 1e-13)));
    CHECK(clearly_positive(s * Vec2(0, 0), s * Vec2(1, 0), s * Vec2(0.5, 1e-11)));
  }
  CHECK_FALSE(clearly_positive(Vec2(1, 1), Vec2(1, 1), Vec2(1, 1)));
}
