// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_anchors.h"

#include <catch2/catch.hpp>

#include "formats/format_test_support.h"

using namespace morphkit;

namespace {

Points2 square(double size) {
  Points2 P(4, 2);
  P << 0, 0, size, 0, size, size, 0, size;
  return P;
}

std::vector<AnchorPair> read_text(const test::ScratchDir& scratch, const std::string& text) {
  test::write_file(scratch.path("anchors.json"), text);
  return read_anchors(scratch.path("anchors.json"), square(1), square(10));
}

}  // namespace

TEST_CASE("read_anchors: index pairs, snapped points and mixed entries") {
  test::ScratchDir scratch;
  const auto anchors = read_text(scratch, R"({"version": 1, "anchors": [
      [0, 1],
      {"source": [0.9, 0.1], "target": [9.7, 11]},
      [3, 0]]})");
  REQUIRE(anchors.size() == 3);
  CHECK(anchors[0].source == 0);
  CHECK(anchors[0].target == 1);
  CHECK(anchors[1].source == 1);
  CHECK(anchors[1].target == 2);
  CHECK(anchors[2].source == 3);
  CHECK(anchors[2].target == 0);
  CHECK(read_text(scratch, R"({"anchors": []})").empty());
}

TEST_CASE("read_anchors: malformed entries give FormatError with the JSON path") {
  test::ScratchDir scratch;
  const std::string file = scratch.path("anchors.json");
  const std::pair<const char*, const char*> cases[] = {
      {"nope", "not valid JSON"},
      {R"({"version": 1})", "missing field \"anchors\""},
      {R"({"version": 3, "anchors": []})", "version: unsupported version 3"},
      {R"({"anchors": [[0, 1, 2]]})", "anchors[0]: expected 2 elements, got 3"},
      {R"({"anchors": [[0, 1], [0.5, 1]]})", "anchors[1][0]: expected an integer, got number"},
      {R"({"anchors": [[0, 1000000000000]]})", "anchors[0][1]: integer 1000000000000 out of range"},
      {R"({"anchors": ["a"]})", "anchors[0]: expected [i, j] or"},
      {R"({"anchors": [{"source": [0, 0]}]})", "anchors[0]: missing field \"target\""},
      {R"({"anchors": [{"source": [0, 0], "target": [0, "y"]}]})",
       "anchors[0].target[1]: expected a number, got string"},
  };
  for (const auto& [text, expected] : cases) {
    INFO(text);
    CHECK_THAT(test::format_error_message([&] { read_text(scratch, text); }),
               Catch::StartsWith(file + ": " + expected));
  }
  CHECK_THROWS_AS(read_anchors(scratch.path("missing.json"), square(1), square(1)), FormatError);
}
