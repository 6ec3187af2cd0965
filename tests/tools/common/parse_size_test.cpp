// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/parse_size.h"

#include <CLI/CLI.hpp>
#include <catch2/catch.hpp>

using morphkit::tools::parse_size;

TEST_CASE("parse_size: WxH in 1..16384") {
  CHECK(parse_size("640x480") == std::vector<int>{640, 480});
  CHECK(parse_size("1X16384") == std::vector<int>{1, 16384});
  for (const char* bad : {"640", "0x10", "10x16385", "10x10x", "axb", "-3x4"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_size(bad), CLI::ValidationError);
  }
}
