// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/parse_finite_number.h"

#include <catch2/catch.hpp>

using namespace morphkit;

TEST_CASE("parse finite number: whole finite numbers only", "[formats]") {
  double v = 7;
  CHECK(parse_finite_number("1.5", v));
  CHECK(v == 1.5);
  CHECK(parse_finite_number("-2e-3", v));
  CHECK(v == -2e-3);
  v = 7;
  for (const char* bad : {"", "x", "1.5x", "1,5", "inf", "-inf", "nan", "1e999", " "}) {
    INFO(bad);
    CHECK_FALSE(parse_finite_number(bad, v));
    CHECK(v == 7);  // untouched
  }
}
