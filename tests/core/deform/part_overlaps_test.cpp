// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/part_overlaps.h"

#include <array>
#include <catch2/catch.hpp>
#include <map>

#include "core/errors.h"
#include "core/geometry/triangle_intersection_area.h"
#include "core/posture/random.h"

using namespace morphkit;

TEST_CASE("part overlaps: two overlapping parts, one apart, a threshold", "[deform]") {
  Points2 V(9, 2);
  V << 0, 0, 2, 0, 0, 2,       // part 0
      1, 0, 3, 0, 1, 2,        // part 2, overlapping part 0 by a triangle of area 0.5
      10, 10, 11, 10, 10, 11;  // part 1, far away
  Triangles F(3, 3);
  F << 0, 1, 2, 3, 4, 5, 6, 7, 8;
  Eigen::VectorXi part(3);
  part << 0, 2, 1;
  using Pairs = std::vector<std::pair<int, int>>;
  CHECK(part_overlaps(V, F, part, 1.0, 0.4) == Pairs{{0, 2}});
  CHECK(part_overlaps(V, F, part, 1.0, 0.6).empty());
  // A clockwise (folded) triangle overlaps the same.
  Triangles G = F;
  G.row(1) << 3, 5, 4;
  CHECK(part_overlaps(V, G, part, 1.0, 0.4) == Pairs{{0, 2}});
  // One part: nothing to report.
  CHECK(part_overlaps(V, F, Eigen::VectorXi::Zero(3), 1.0, 0.0).empty());
}

TEST_CASE("part overlaps: the verdicts of a brute-force sum over all pairs", "[deform]") {
  Random r(42);
  for (int trial = 0; trial < 10; ++trial) {
    const int nf = 60;
    Points2 V(3 * nf, 2);
    Triangles F(nf, 3);
    Eigen::VectorXi part(nf);
    for (int f = 0; f < nf; ++f) {
      const Vec2 c(r.uniform(0, 20), r.uniform(0, 20));
      for (int k = 0; k < 3; ++k)
        V.row(3 * f + k) = (c + Vec2(r.uniform(-2, 2), r.uniform(-2, 2))).transpose();
      F.row(f) << 3 * f, 3 * f + 1, 3 * f + 2;
      part[f] = static_cast<int>(r.uniform() * 5);
    }
    const double min_area = 1.0;
    std::map<std::pair<int, int>, double> area;
    for (int f = 0; f < nf; ++f)
      for (int g = f + 1; g < nf; ++g) {
        if (part[f] == part[g]) continue;
        auto tri = [&](int t) {
          std::array<Vec2, 3> x = {V.row(F(t, 0)).transpose(), V.row(F(t, 1)).transpose(),
                                   V.row(F(t, 2)).transpose()};
          if (orient2(x[0], x[1], x[2]) < 0) std::swap(x[1], x[2]);
          return x;
        };
        area[std::minmax(part[f], part[g])] += triangle_intersection_area(tri(f), tri(g));
      }
    std::vector<std::pair<int, int>> expected;
    for (const auto& [pair, a] : area)
      if (a > min_area) expected.push_back(pair);
    CHECK(part_overlaps(V, F, part, 3.0, min_area) == expected);
  }
}

TEST_CASE("part overlaps: bad input throws", "[deform]") {
  Points2 V(3, 2);
  V << 0, 0, 1, 0, 0, 1;
  Triangles F(1, 3);
  F << 0, 1, 2;
  CHECK_THROWS_AS(part_overlaps(V, F, Eigen::VectorXi::Zero(2), 1.0, 0.5), InvalidInput);
  CHECK_THROWS_AS(part_overlaps(V, F, Eigen::VectorXi::Constant(1, -1), 1.0, 0.5), InvalidInput);
  F(0, 2) = 3;
  CHECK_THROWS_AS(part_overlaps(V, F, Eigen::VectorXi::Zero(1), 1.0, 0.5), InvalidInput);
}
