// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/obj_material.h"

#include <catch2/catch.hpp>
#include <sstream>

#include "core/errors.h"

using namespace morphkit;

TEST_CASE("write_obj_material: one unlit material naming the texture") {
  std::ostringstream out;
  write_obj_material(out, "../textures/human.png");
  CHECK(out.str() ==
        "# morphkit\nnewmtl texture\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nd 1\nillum 0\n"
        "map_Kd ../textures/human.png\n");
}

TEST_CASE("write_obj_material: an empty path or one with a line break is refused") {
  std::ostringstream out;
  CHECK_THROWS_AS(write_obj_material(out, ""), InvalidInput);
  CHECK_THROWS_AS(write_obj_material(out, "a.png\nnewmtl x"), InvalidInput);
}
