// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/overlay_pair_triangulation.h"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/check_helpers.h"
#include "support/test_polygons.h"

namespace {

using morphkit::overlay_pair_triangulation;
using morphkit::PairTriangulation;
using morphkit::Vec2;
using morphkit::test::pair_problem;
using morphkit::test::points;

}  // namespace

TEST_CASE("overlay_pair_triangulation: a polygon paired with itself needs no Steiner point") {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const int n = 6 + static_cast<int>(seed) * 3;
    const std::vector<Vec2> p = points(morphkit::test::random_polygon(n, seed));
    const PairTriangulation t = overlay_pair_triangulation(p, p);
    INFO("seed " << seed << ", n " << n);
    CHECK(pair_problem(p, p, t) == "");
    CHECK(t.steiner_first.empty());
    CHECK(t.triangles.size() == static_cast<size_t>(n - 2));
  }
}

TEST_CASE("overlay_pair_triangulation: random pairs of different families are valid") {
  int steiner = 0;
  for (std::uint64_t seed = 0; seed < 120; ++seed) {
    const int n = 8 + static_cast<int>(seed % 40);
    const std::vector<Vec2> p = points(morphkit::test::random_polygon(n, 3 * seed));
    const std::vector<Vec2> q = points(morphkit::test::random_polygon(n, 3 * seed + 1));
    INFO("seed " << seed << ", n " << n);
    const PairTriangulation t = overlay_pair_triangulation(p, q);
    CHECK(pair_problem(p, q, t) == "");
    steiner += static_cast<int>(t.steiner_first.size());
  }
  CHECK(steiner > 0);
}

TEST_CASE("overlay_pair_triangulation: swapping the polygons swaps the Steiner points") {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const int n = 10 + static_cast<int>(seed);
    const std::vector<Vec2> p = points(morphkit::test::random_star(n, seed));
    const std::vector<Vec2> q = points(morphkit::test::random_spiky(n, seed + 100));
    const PairTriangulation a = overlay_pair_triangulation(p, q);
    const PairTriangulation b = overlay_pair_triangulation(q, p);
    INFO("seed " << seed);
    CHECK(a.triangles == b.triangles);
    CHECK(a.steiner_first == b.steiner_second);
    CHECK(a.steiner_second == b.steiner_first);
  }
}

TEST_CASE("overlay_pair_triangulation: the corpus pairs, Fig. 3.1 with Steiner points") {
  const auto cases = morphkit::test::corpus();
  REQUIRE(cases.size() >= 8);
  for (const auto& c : cases) {
    // The corpus gives either orientation; the overlay wants counter-clockwise.
    const bool ccw = morphkit::signed_area2(c.source) > 0;
    const std::vector<Vec2> p = points(ccw ? c.source : morphkit::test::reversed(c.source));
    const std::vector<Vec2> q = points(ccw ? c.target : morphkit::test::reversed(c.target));
    INFO(c.name);
    const PairTriangulation t = overlay_pair_triangulation(p, q);
    CHECK(pair_problem(p, q, t) == "");
    if (c.name == "fig31_hexagons") CHECK(!t.steiner_first.empty());  // no common diagonal
  }
}
