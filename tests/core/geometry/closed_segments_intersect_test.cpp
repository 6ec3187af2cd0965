// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/closed_segments_intersect.h"

#include <catch2/catch.hpp>

namespace {

using morphkit::closed_segments_intersect;
using morphkit::Vec2;

TEST_CASE("closed_segments_intersect: crossing, touching, overlapping and apart") {
  Vec2 at(9, 9);
  CHECK(closed_segments_intersect(Vec2(0, 0), Vec2(2, 2), Vec2(0, 2), Vec2(2, 0), &at));
  CHECK(at.isApprox(Vec2(1, 1)));
  CHECK(closed_segments_intersect(Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(1, 5), &at));
  CHECK(at == Vec2(1, 0));  // a T: the touching end point, exactly
  CHECK(closed_segments_intersect(Vec2(0, 0), Vec2(2, 0), Vec2(2, 0), Vec2(3, 1)));  // shared end
  CHECK(closed_segments_intersect(Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(3, 0)));  // overlap
  CHECK_FALSE(closed_segments_intersect(Vec2(0, 0), Vec2(2, 0), Vec2(3, 0), Vec2(4, 0)));
  CHECK_FALSE(closed_segments_intersect(Vec2(0, 0), Vec2(2, 0), Vec2(0, 1), Vec2(2, 1)));
  CHECK_FALSE(
      closed_segments_intersect(Vec2(0, 0), Vec2(2, 2), Vec2(2, 0), Vec2(1.5, 0.5 + 1e-12)));
}

}  // namespace
