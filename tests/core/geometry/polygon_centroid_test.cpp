// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/polygon_centroid.h"

#include <catch2/catch.hpp>

#include "core/errors.h"

namespace {

using morphkit::Points2;
using morphkit::polygon_centroid;

TEST_CASE("polygon_centroid: an L-shape's area centroid, in either orientation") {
  Points2 L(6, 2);
  L << 0, 0, 2, 0, 2, 1, 1, 1, 1, 2, 0, 2;  // three unit squares: centroid (5/6, 5/6)
  const auto c = polygon_centroid(L);
  CHECK(c.x() == Approx(5.0 / 6.0));
  CHECK(c.y() == Approx(5.0 / 6.0));
  const Points2 reversed = L.colwise().reverse();
  CHECK(polygon_centroid(reversed).x() == Approx(5.0 / 6.0));
}

TEST_CASE("polygon_centroid: zero area throws") {
  Points2 P(3, 2);
  P << 0, 0, 1, 1, 2, 2;
  CHECK_THROWS_AS(polygon_centroid(P), morphkit::InvalidInput);
}

}  // namespace
