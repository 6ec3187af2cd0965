// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/pair_list.h"

#include "formats/format_test_support.h"

using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

TEST_CASE("pair list: names relative to the list's folder, comments skipped",
          "[formats][posture]") {
  ScratchDir dir;
  test::write_file(dir.path("l.txt"), "# pairs\n\na_k.csv  a_m.csv\n/abs/k.csv /abs/m.csv\n");
  const auto pairs = read_pair_list(dir.path("l.txt"));
  REQUIRE(pairs.size() == 2);
  CHECK(pairs[0].first == dir.path("a_k.csv"));
  CHECK(pairs[0].second == dir.path("a_m.csv"));
  CHECK(pairs[1].first == "/abs/k.csv");
}

TEST_CASE("pair list: a line with one or three names, or no pair, is a FormatError",
          "[formats][posture]") {
  ScratchDir dir;
  test::write_file(dir.path("l.txt"), "a.csv b.csv\nc.csv\n");
  CHECK_THAT(format_error_message([&] { read_pair_list(dir.path("l.txt")); }),
             Catch::Contains("l.txt: line 2: expected two file names"));
  test::write_file(dir.path("l.txt"), "a b c\n");
  CHECK_THAT(format_error_message([&] { read_pair_list(dir.path("l.txt")); }),
             Catch::Contains("line 1"));
  test::write_file(dir.path("l.txt"), "# nothing\n");
  CHECK_THAT(format_error_message([&] { read_pair_list(dir.path("l.txt")); }),
             Catch::Contains("no pairs"));
}
