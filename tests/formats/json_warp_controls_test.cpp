// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_warp_controls.h"

#include <catch2/catch.hpp>

#include "formats/format_error.h"
#include "formats/format_test_support.h"

using namespace morphkit;

namespace {

WarpControls read_text(const test::ScratchDir& scratch, const std::string& text,
                       WarpControlKind kind) {
  test::write_file(scratch.path("controls.json"), text);
  return read_warp_controls(scratch.path("controls.json"), kind);
}

}  // namespace

TEST_CASE("read_warp_controls: segments become two rows each, points one") {
  test::ScratchDir scratch;
  const WarpControls lines =
      read_text(scratch, R"({"version": 1, "source": [[[1, 2], [3, 4]], [[5, 6], [7, 8.5]]],
                  "target": [[[0, 0], [1, 0]], [[2, 2], [2, 3]]]})",
                WarpControlKind::lines);
  REQUIRE(lines.source.rows() == 4);
  REQUIRE(lines.target.rows() == 4);
  CHECK(lines.source(3, 1) == 8.5);
  CHECK(lines.target(3, 1) == 3);
  const WarpControls points = read_text(
      scratch, R"({"version": 1, "source": [[1, 2], [3, 4], [5, 6]], "target": [[0, 0]]})",
      WarpControlKind::points);
  CHECK(points.source.rows() == 3);
  CHECK(points.target.rows() == 1);  // counts are compared by core/warp
  CHECK(points.source(2, 0) == 5);
}

TEST_CASE("read_warp_controls: malformed files name the file and the JSON path") {
  test::ScratchDir scratch;
  const auto message = [&](const std::string& text, WarpControlKind kind) {
    return test::format_error_message([&] { read_text(scratch, text, kind); });
  };
  CHECK_THAT(message(R"({"source": [], "target": []})", WarpControlKind::points),
             Catch::Contains("controls.json") && Catch::Contains("version"));
  CHECK_THAT(message(R"({"version": 1, "source": [[1, 2]]})", WarpControlKind::points),
             Catch::Contains("target"));
  CHECK_THAT(
      message(R"({"version": 1, "source": [[[1, 2]]], "target": []})", WarpControlKind::lines),
      Catch::Contains("source[0]"));
  CHECK_THAT(
      message(R"({"version": 1, "source": [[1, "x"]], "target": []})", WarpControlKind::points),
      Catch::Contains("source[0][1]"));
  CHECK_THAT(message("{", WarpControlKind::points), Catch::Contains("not valid JSON"));
}
