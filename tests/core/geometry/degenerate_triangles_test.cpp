// SPDX-License-Identifier: GPL-3.0-or-later
// degenerate_triangles(): flags triangles whose height over the longest edge is at most 1e-10 of
// the mesh's size (and clockwise ones), not small but well-shaped ones; scale invariant.
#include "core/geometry/degenerate_triangles.h"

#include <catch2/catch.hpp>
#include <random>

#include "core/errors.h"

using morphkit::Points2;
using morphkit::Triangles;

TEST_CASE("degenerate_triangles: slivers and clockwise triangles, not small fat ones") {
  Points2 V(7, 2);
  V << 0, 0, 100, 0, 50, 80,     // a fat triangle of the mesh's size
      50, 1e-9,                  // 50, 1e-9: height 1e-9 over a 100 edge, diagonal ~128: flagged
      1, 1, 1.001, 1, 1, 1.001;  // a tiny fat triangle
  Triangles F(4, 3);
  F << 0, 1, 2,  // fat
      0, 1, 3,   // sliver
      4, 5, 6,   // tiny but fat
      0, 2, 1;   // clockwise
  REQUIRE(morphkit::degenerate_triangles(V, F) == std::vector<int>{1, 3});
}

TEST_CASE("degenerate_triangles: the threshold is relative to the mesh's size") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    Points2 V(4, 2);
    V << 0, 0, 1, 0, u(rng), 0.2 + u(rng), u(rng), (u(rng) < 0.5 ? 1e-13 : 1e-8) * u(rng);
    Triangles F(2, 3);
    F << 0, 1, 2, 0, 1, 3;
    const auto base = morphkit::degenerate_triangles(V, F);
    for (const double scale : {1e-6, 1e3, 1e8}) {
      const Points2 W = V * scale;
      REQUIRE(morphkit::degenerate_triangles(W, F) == base);
    }
    const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
    const bool sliver = V(3, 1) <= morphkit::kDegenerateHeight * diagonal;
    REQUIRE(base == (sliver ? std::vector<int>{1} : std::vector<int>{}));
  }
}

TEST_CASE("degenerate_triangles: no triangles, and an index out of range") {
  Points2 V(3, 2);
  V << 0, 0, 1, 0, 0, 1;
  REQUIRE(morphkit::degenerate_triangles(V, Triangles(0, 3)).empty());
  Triangles F(1, 3);
  F << 0, 1, 3;
  REQUIRE_THROWS_AS(morphkit::degenerate_triangles(V, F), morphkit::InvalidInput);
}
