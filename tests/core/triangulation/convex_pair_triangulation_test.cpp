// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/convex_pair_triangulation.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/check_helpers.h"
#include "support/test_polygons.h"

namespace {

using morphkit::PairTriangulation;
using morphkit::triangulate_convex_pair;
using morphkit::Vec2;
using morphkit::test::pair_problem;
using morphkit::test::points;

// n points on an ellipse at uneven increasing angles: strictly convex, counter-clockwise.
std::vector<Vec2> ellipse(int n, double phase) {
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * (i + 0.3 * std::sin(phase + 1.3 * i)) / n;
    out.emplace_back(3 * std::cos(a) + 1, std::sin(a) - 2);
  }
  return out;
}

}  // namespace

TEST_CASE("triangulate_convex_pair: random polygons map onto a convex polygon") {
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    const int n = 8 + static_cast<int>(seed % 60);
    const std::vector<Vec2> free = points(morphkit::test::random_polygon(n, seed));
    const std::vector<Vec2> convex = ellipse(n, static_cast<double>(seed));
    INFO("seed " << seed << ", n " << n);
    const PairTriangulation t = triangulate_convex_pair(free, convex);
    CHECK(pair_problem(free, convex, t) == "");
    CHECK(t.steiner_first.empty());  // a strictly convex target has no straight side to avoid
    CHECK(t.triangles.size() == static_cast<size_t>(n - 2));
  }
}

TEST_CASE("triangulate_convex_pair: an edge along a straight side of the convex polygon is split") {
  // The free polygon's ear 0, 1, 2 gives it the edge 0-2; in the convex one, 0, 1 and 2 lie on its
  // bottom side, where that edge would be a zero-area triangle.
  const std::vector<Vec2> free = points(morphkit::test::polygon({0, 0, 1, -1, 2, 0, 2, 1, 0, 1}));
  const std::vector<Vec2> convex = points(morphkit::test::polygon({0, 0, 1, 0, 2, 0, 2, 1, 0, 1}));
  const PairTriangulation t = triangulate_convex_pair(free, convex);
  CHECK(pair_problem(free, convex, t) == "");
  REQUIRE(t.steiner_first.size() == 1);
  CHECK(t.steiner_first[0] == Vec2(1, 0));  // the midpoint of 0-2 in the free polygon
  CHECK(t.steiner_second[0].y() > 0);       // mapped inside the convex polygon
}

TEST_CASE("triangulate_convex_pair: convex polygons with straight sides (link-path chords)") {
  // Convex polygons whose sides carry collinear points, as link paths leave on straight chords.
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const int corners = 3 + static_cast<int>(seed % 4), per_side = 1 + static_cast<int>(seed % 3);
    std::vector<Vec2> convex;
    const std::vector<Vec2> c = ellipse(corners, static_cast<double>(seed));
    for (int k = 0; k < corners; ++k)
      for (int j = 0; j <= per_side; ++j) {
        const double f = static_cast<double>(j) / (per_side + 1);
        convex.push_back((1 - f) * c[k] + f * c[(k + 1) % corners]);
      }
    const int n = static_cast<int>(convex.size());
    const std::vector<Vec2> free = points(n >= 8 ? morphkit::test::random_polygon(n, seed)
                                                 : morphkit::test::random_spiky(n, seed));
    INFO("seed " << seed << ", n " << n);
    const PairTriangulation t = triangulate_convex_pair(free, convex);
    CHECK(pair_problem(free, convex, t) == "");
  }
}
