// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/sub_polygon_pair.h"

#include <catch2/catch.hpp>
#include <vector>

#include "core/errors.h"
#include "core/geometry/polygon_angles.h"
#include "core/triangulation/check_helpers.h"
#include "support/test_polygons.h"

using morphkit::SubPolygonPair;
using morphkit::Vec2;
using morphkit::test::points;
using morphkit::test::polygon;

TEST_CASE("SubPolygonPair: angles, reflex candidates and chord keys", "[triangulation]") {
  // An L (reflex at 3) paired with a pentagon-like hexagon (reflex at 1), global ids 10..15.
  const std::vector<Vec2> ell = points(polygon({0, 0, 3, 0, 3, 1, 1, 1, 1, 3, 0, 3}));
  const std::vector<Vec2> dent = points(polygon({0, 0, 1, 0.5, 2, 0, 2, 2, 1, 2.5, 0, 2}));
  const SubPolygonPair pair(ell, dent, {15, 11, 12, 13, 14, 10});
  CHECK(pair.size() == 6);
  CHECK(pair.candidates() == std::vector<int>{1, 3});
  CHECK(pair.reflex_count(0) == 1);
  CHECK(pair.reflex_count(1) == 1);
  CHECK(pair.is_reflex(0, 3));
  CHECK_FALSE(pair.is_reflex(0, 1));
  CHECK(pair.angle(0, 3) == Approx(1.5 * M_PI));
  CHECK(pair.angle(0, 0) == Approx(0.5 * M_PI));
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < 6; ++i)
      CHECK(pair.angle(s, i) == morphkit::interior_angle(pair.polygon(s), i));
  CHECK(pair.chord_key(0, 5) == std::pair<int, int>{10, 15});
  CHECK(pair.chord_key(5, 0) == std::pair<int, int>{10, 15});
}

TEST_CASE("SubPolygonPair: sight lines are computed on demand unless supplied", "[triangulation]") {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const int n = 10 + static_cast<int>(seed) * 4;
    const std::vector<Vec2> p = points(morphkit::test::random_polygon(n, seed));
    const std::vector<Vec2> q = points(morphkit::test::random_polygon(n, seed + 50));
    std::vector<int> ids(n);
    for (int i = 0; i < n; ++i) ids[i] = 3 * i;
    SubPolygonPair pair(p, q, ids);
    for (int s = 0; s < 2; ++s)
      for (int i = 0; i < n; ++i)
        CHECK(pair.sight_lines(s, i) == pair.visibility(s).visible_vertices(i));
    pair.set_sight_lines(1, 2, {0, 4});
    CHECK(pair.sight_lines(1, 2) == std::vector<int>{0, 4});
    CHECK(pair.sight_lines(0, 2) == pair.visibility(0).visible_vertices(2));
  }
}

TEST_CASE("SubPolygonPair: a polygon is triangulated only when its visibility is asked for",
          "[triangulation]") {
  const std::vector<Vec2> square = points(polygon({0, 0, 1, 0, 1, 1, 0, 1}));
  const std::vector<Vec2> bow = points(polygon({0, 0, 1, 0, 0, 1, 1, 1}));
  SubPolygonPair pair(square, bow, {0, 1, 2, 3});
  pair.set_sight_lines(1, 0, {1, 3});
  CHECK(pair.sight_lines(1, 0) == std::vector<int>{1, 3});  // supplied: no triangulation needed
  CHECK(pair.visibility(0).visible_vertices(0) == std::vector<int>{1, 2, 3});
  CHECK_THROWS_AS(pair.visibility(1), morphkit::InvalidInput);
  CHECK_THROWS_AS(pair.sight_lines(1, 1), morphkit::InvalidInput);
}
