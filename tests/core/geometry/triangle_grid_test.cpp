// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/triangle_grid.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>

#include "core/errors.h"
#include "core/geometry/point_triangle_distance.h"
#include "core/posture/random.h"

using namespace morphkit;

namespace {

// A 10 x 10 square grid of unit cells, two triangles each, with a 2 x 2 hole at (4..6, 4..6).
void holed_grid(Points2& V, Triangles& F) {
  V.resize(121, 2);
  for (int j = 0; j <= 10; ++j)
    for (int i = 0; i <= 10; ++i) V.row(j * 11 + i) << i, j;
  std::vector<std::array<int, 3>> tris;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      if (i >= 4 && i < 6 && j >= 4 && j < 6) continue;
      const int a = j * 11 + i;
      tris.push_back({a, a + 1, a + 12});
      tris.push_back({a, a + 12, a + 11});
    }
  F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t f = 0; f < tris.size(); ++f)
    F.row(static_cast<Eigen::Index>(f)) << tris[f][0], tris[f][1], tris[f][2];
}

}  // namespace

TEST_CASE("triangle grid: near_mesh agrees with a brute-force distance", "[geometry]") {
  Points2 V;
  Triangles F;
  holed_grid(V, F);
  const TriangleGrid grid(V, F, 2.0);
  CHECK(grid.nx() == 6);
  CHECK(grid.ny() == 6);
  CHECK(grid.near_mesh(Vec2(1, 1), 0.1));
  CHECK_FALSE(grid.near_mesh(Vec2(5, 5), 0.5));  // the middle of the hole
  CHECK(grid.near_mesh(Vec2(5, 4.4), 0.5));
  CHECK_FALSE(grid.near_mesh(Vec2(-3, 5), 0.5));  // outside the grid altogether
  Random r(36);
  for (int i = 0; i < 500; ++i) {
    const Vec2 p(r.uniform(-2, 12), r.uniform(-2, 12));
    const double tol = r.uniform(0, 1.5);
    double d = std::numeric_limits<double>::infinity();
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      d = std::min(d, point_triangle_distance(p, V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))));
    CHECK(grid.near_mesh(p, tol) == (d <= tol));
  }
}

TEST_CASE("triangle grid: every triangle is listed in each cell its box touches", "[geometry]") {
  Points2 V;
  Triangles F;
  holed_grid(V, F);
  const TriangleGrid grid(V, F, 3.0);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    Eigen::RowVector2d lo = V.row(F(f, 0)), hi = lo;
    for (int k = 1; k < 3; ++k) {
      lo = lo.cwiseMin(V.row(F(f, k)));
      hi = hi.cwiseMax(V.row(F(f, k)));
    }
    for (int r = 0; r < grid.ny(); ++r)
      for (int c = 0; c < grid.nx(); ++c) {
        const auto& in = grid.cell(c, r);
        const bool listed = std::find(in.begin(), in.end(), f) != in.end();
        const bool touches = c >= grid.col(lo.x()) && c <= grid.col(hi.x()) &&
                             r >= grid.row(lo.y()) && r <= grid.row(hi.y());
        CHECK(listed == touches);
      }
  }
  CHECK(grid.col(-100) == 0);
  CHECK(grid.col(100) == grid.nx() - 1);
  CHECK(grid.row(4.5) == 1);
}

TEST_CASE("triangle grid: far stray vertices cap the cell count; bad input throws", "[geometry]") {
  Points2 V(4, 2);
  V << 0, 0, 1, 0, 0, 1, 1e6, 1e6;
  Triangles F(1, 3);
  F << 0, 1, 2;
  const TriangleGrid grid(V, F, 0.5);
  CHECK(grid.nx() <= 513);
  CHECK(grid.ny() <= 513);
  CHECK(grid.near_mesh(Vec2(0.2, 0.2), 0.0));
  CHECK_THROWS_AS(TriangleGrid(Points2(0, 2), Triangles(0, 3), 1.0), InvalidInput);
  F(0, 2) = 4;
  CHECK_THROWS_AS(TriangleGrid(V, F, 1.0), InvalidInput);
  V(3, 0) = std::numeric_limits<double>::quiet_NaN();
  F(0, 2) = 2;
  CHECK_THROWS_AS(TriangleGrid(V, F, 1.0), InvalidInput);
}
