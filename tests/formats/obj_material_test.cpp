// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/obj_material.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/format_test_support.h"

using namespace morphkit;

TEST_CASE("write_obj_material: one unlit material naming the texture relative to the .mtl") {
  test::ScratchDir dir;
  std::filesystem::create_directories(dir.path("obj"));
  write_obj_material(dir.path("obj/m.mtl"), dir.path("textures/../textures/human.png"));
  CHECK(test::read_file(dir.path("obj/m.mtl")) ==
        "# morphkit\nnewmtl texture\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nd 1\nillum 0\n"
        "map_Kd ../textures/human.png\n");
  write_obj_material(dir.path("m.mtl"), dir.path("human.png"));
  CHECK_THAT(test::read_file(dir.path("m.mtl")), Catch::EndsWith("\nmap_Kd human.png\n"));
}

TEST_CASE("write_obj_material: bad texture paths and unwritable files are refused") {
  test::ScratchDir dir;
  CHECK_THROWS_AS(write_obj_material(dir.path("m.mtl"), ""), InvalidInput);
  CHECK_THROWS_AS(write_obj_material(dir.path("m.mtl"), "a.png\nnewmtl x"), InvalidInput);
  CHECK_THROWS_AS(write_obj_material("/nonexistent-dir/m.mtl", "a.png"), OutputError);
  CHECK(dir.entries().empty());
}
