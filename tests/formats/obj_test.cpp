// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/obj.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "formats/texture_coordinates.h"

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

TEST_CASE("write_obj: y up flips y and the winding; vt, mtllib and usemtl agree with v and f") {
  Points2 V(3, 2);
  V << 0, 0, 3, 0, 0, 1;
  Triangles F(1, 3);
  F << 0, 1, 2;
  ObjOptions o;
  o.frame = mesh_file_frame(true);
  o.uv = texture_coordinates(V, 4, 2);
  o.mtllib = "morph.mtl";
  std::ostringstream out;
  write_obj(out, V, F, o);
  CHECK(out.str() ==
        "# morphkit: 3 vertices, 1 triangles\n"
        "mtllib morph.mtl\n"
        "v 0 0 0\nv 3 0 0\nv 0 -1 0\n"
        "vt 0.125 0.75\nvt 0.875 0.75\nvt 0.125 0.25\n"
        "usemtl texture\n"
        "f 1/1 3/3 2/2\n");
}

TEST_CASE("write_obj: texture coordinates of the wrong size or not finite are refused") {
  const Points2 V = Points2::Identity(3, 2);
  const Triangles F = Triangles::Constant(1, 3, 0);
  ObjOptions o;
  o.uv = Points2::Zero(2, 2);
  std::ostringstream out;
  CHECK_THROWS_AS(write_obj(out, V, F, o), InvalidInput);
  o.uv = Points2::Zero(3, 2);
  o.uv(1, 1) = NAN;
  CHECK_THROWS_AS(write_obj(out, V, F, o), InvalidInput);
}
