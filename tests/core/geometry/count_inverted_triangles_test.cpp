// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/count_inverted_triangles.h"

#include <catch2/catch.hpp>

#include "core/geometry/vec2.h"
#include "core/posture/random.h"

using namespace morphkit;

TEST_CASE("count inverted triangles: clockwise and degenerate count, counter-clockwise not",
          "[geometry]") {
  Points2 V(4, 2);
  V << 0, 0, 1, 0, 0, 1, 2, 0;
  Triangles F(4, 3);
  F << 0, 1, 2,  // counter-clockwise
      0, 2, 1,   // clockwise
      0, 1, 3,   // collinear: zero area
      1, 2, 0;   // counter-clockwise, another start
  CHECK(count_inverted_triangles(V, F) == 2);
  CHECK(count_inverted_triangles(V, Triangles(0, 3)) == 0);
}

TEST_CASE("count inverted triangles: a mirror inverts exactly the non-degenerate ones",
          "[geometry]") {
  Random r(34);
  Points2 V(30, 2);
  for (int i = 0; i < 30; ++i) V.row(i) << r.uniform(), r.uniform();
  Triangles F(100, 3);
  for (int f = 0; f < 100; ++f)
    F.row(f) << static_cast<int>(r.uniform() * 30), static_cast<int>(r.uniform() * 30),
        static_cast<int>(r.uniform() * 30);
  int degenerate = 0;
  for (int f = 0; f < 100; ++f)
    degenerate += orient2(V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))) == 0;
  Points2 mirrored = V;
  mirrored.col(0) *= -1;
  CHECK(count_inverted_triangles(V, F) + count_inverted_triangles(mirrored, F) == 100 + degenerate);
}
