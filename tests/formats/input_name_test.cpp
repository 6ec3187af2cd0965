// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/input_name.h"

#include <catch2/catch.hpp>

TEST_CASE("input_name: - is <stdin>, every other path is itself") {
  CHECK(morphkit::input_name("-") == "<stdin>");
  CHECK(morphkit::input_name("mesh.json") == "mesh.json");
  CHECK(morphkit::input_name("./-") == "./-");
  CHECK(morphkit::input_name("--") == "--");
  CHECK(morphkit::input_name("") == "");
}
