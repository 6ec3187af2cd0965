// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/obj.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "core/errors.h"

using namespace morphkit;

TEST_CASE("write_obj: vertices at z = 0 and 1-based faces") {
  Points2 V(4, 2);
  V << 0, 0, 1, 0, 1, 1, 0.1, 1e-5;
  Triangles F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  std::ostringstream out;
  write_obj(out, V, F);
  CHECK(out.str() ==
        "# morphkit: 4 vertices, 2 triangles\n"
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.1 1e-05 0\n"
        "f 1 2 3\nf 1 3 4\n");
}

TEST_CASE("write_obj: rejects non-finite coordinates and out-of-range indices") {
  Points2 V(3, 2);
  V << 0, 0, 1, 0, 0, INFINITY;
  Triangles F(1, 3);
  F << 0, 1, 2;
  std::ostringstream out;
  CHECK_THROWS_AS(write_obj(out, V, F), InvalidInput);
  V(2, 1) = 1;
  F(0, 2) = 3;
  CHECK_THROWS_AS(write_obj(out, V, F), InvalidInput);
}
