// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_polygon.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>

#include "core/errors.h"
#include "formats/format_test_support.h"

using namespace morphkit;

namespace {

Points2 read_text(const std::string& text) {
  std::istringstream in(text);
  return read_polygon_json(in, "p.json");
}

std::string written(const Points2& P) {
  std::ostringstream out;
  write_polygon_json(out, P);
  return out.str();
}

// Coordinates of every magnitude and awkward decimal expansions.
Points2 awkward_polygon(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  Points2 P(n, 2);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 2; ++k) P(i, k) = std::ldexp(mantissa(rng), exponent(rng) / 10 * (i % 3));
  }
  P(0, 0) = 0.1;
  P(0, 1) = 1.0 / 3.0;
  return P;
}

}  // namespace

TEST_CASE("write_polygon_json: round trip is exact and re-writing is byte-identical") {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Points2 P = awkward_polygon(3 + static_cast<int>(seed), seed);
    const std::string text = written(P);
    const Points2 back = read_text(text);
    REQUIRE(back.rows() == P.rows());
    CHECK((back.array() == P.array()).all());
    CHECK(written(back) == text);
  }
}

TEST_CASE("write_polygon_json: layout is one vertex per line with version 1") {
  Points2 P(3, 2);
  P << 0, 0, 1.5, 0, 0.1, 2;
  CHECK(
      written(P) ==
      "{\n  \"version\": 1,\n  \"polygon\": [\n    [0, 0],\n    [1.5, 0],\n    [0.1, 2]\n  ]\n}\n");
  CHECK_THROWS_AS(written(Points2::Constant(3, 2, NAN)), InvalidInput);
}

TEST_CASE("read_polygon_json: accepts integers, huge numbers, no version and extra fields") {
  const Points2 P = read_text(R"({"polygon": [[0, 0], [1e300, -2], [3, 1.5e-300]], "note": "x"})");
  REQUIRE(P.rows() == 3);
  CHECK(P(1, 0) == 1e300);
  CHECK(P(2, 1) == 1.5e-300);
  CHECK(read_text(R"({"version": 1, "polygon": []})").rows() == 0);
}

TEST_CASE("read_polygon_json: malformed input names the file and the JSON path") {
  const std::pair<const char*, const char*> cases[] = {
      {"", "p.json: not valid JSON: parse error at line 1, column 1"},
      {"{\"polygon\": [[0, 0],]}", "p.json: not valid JSON: parse error at line 1, column 21"},
      {"[[0, 0]]", "p.json: expected an object, got array"},
      {"{}", "p.json: missing field \"polygon\""},
      {"{\"polygon\": {}}", "p.json: polygon: expected an array, got object"},
      {"{\"polygon\": [[0, 0], 5]}", "p.json: polygon[1]: expected an array, got number"},
      {"{\"polygon\": [[0, 0, 0]]}", "p.json: polygon[0]: expected 2 elements, got 3"},
      {"{\"polygon\": [[0, 0], [1, \"2\"]]}",
       "p.json: polygon[1][1]: expected a number, got string"},
      {"{\"polygon\": [[null, 0]]}", "p.json: polygon[0][0]: expected a number, got null"},
      {"{\"version\": 4, \"polygon\": []}", "p.json: version: unsupported version 4"},
      {"{\"version\": \"1\", \"polygon\": []}", "p.json: version: unsupported version \"1\""},
      {"{\"polygon\": [[1e400, 0]]}", "p.json: not valid JSON: number overflow"},
  };
  for (const auto& [text, expected] : cases) {
    INFO(text);
    CHECK_THAT(test::format_error_message([&] { read_text(text); }), Catch::StartsWith(expected));
  }
}

TEST_CASE("polygon JSON with holes: version 2, exact round trip, version 1 without holes") {
  Points2 P(4, 2), H(3, 2);
  P << 0, 0, 10, 0, 10, 10, 0, 10;
  H << 2, 2, 3, 5, 4.25, 2;
  std::ostringstream out;
  const Points2 H2 = (H.array() + 4.0).matrix();
  write_polygon_json(out, P, {H, H2});
  const std::string text = out.str();
  CHECK(text.find("\"version\": 2") != std::string::npos);
  std::istringstream in(text);
  std::vector<Points2> holes;
  CHECK(read_polygon_json(in, "p.json", &holes) == P);
  REQUIRE(holes.size() == 2);
  CHECK(holes[0] == H);
  CHECK(holes[1] == H2);
  std::ostringstream again;
  write_polygon_json(again, P, holes);
  CHECK(again.str() == text);
  CHECK(written(P).find("\"version\": 1") != std::string::npos);  // no holes: as before
}

TEST_CASE("polygon JSON with holes: never silently filled, and checked like the outer loop") {
  const std::string with_hole =
      R"({"polygon": [[0, 0], [9, 0], [0, 9]], "holes": [[[1, 1], [2, 1], [1, 2]]]})";
  // A reader that takes no holes refuses the file rather than dropping them.
  CHECK_THAT(test::format_error_message([&] { read_text(with_hole); }),
             Catch::Contains("p.json: holes: this reader takes a polygon without holes"));
  std::vector<Points2> holes;
  const auto read_holes = [&](const std::string& text) {
    holes.clear();
    std::istringstream in(text);
    return read_polygon_json(in, "p.json", &holes);
  };
  read_holes(with_hole);
  CHECK(holes.size() == 1);
  CHECK_THAT(test::format_error_message([&] {
               read_holes(R"({"version": 1, "polygon": [[0, 0], [9, 0], [0, 9]],
                             "holes": [[[1, 1], [2, 1], [1, 2]]]})");
             }),
             Catch::Contains("holes: holes need \"version\": 2"));
  CHECK_THAT(
      test::format_error_message([&] {
        read_holes(R"({"polygon": [[0, 0], [9, 0], [0, 9]], "holes": [[[1, 1], [2, "x"]]]})");
      }),
      Catch::Contains("holes[0][1][1]"));
  CHECK_THAT(test::format_error_message(
                 [&] { read_holes(R"({"version": 4, "polygon": [[0, 0], [9, 0], [0, 9]]})"); }),
             Catch::Contains("this build reads version 1 to 3"));
  read_holes(R"({"polygon": [[0, 0], [9, 0], [0, 9]], "holes": []})");
  CHECK(holes.empty());
}

TEST_CASE("polygon JSON of several parts: version 3 components, exact round trip") {
  Points2 P(4, 2), H(3, 2), R(3, 2);
  P << 0, 0, 10, 0, 10, 10, 0, 10;
  H << 2, 2, 3, 5, 4.25, 2;
  R << 20, 0, 25, 0, 20, 5;
  const std::vector<PolygonWithHoles> more{{R, {}}, {(P.array() + 30.0).matrix(), {H}}};
  std::ostringstream out;
  write_polygon_json(out, P, {H}, more);
  const std::string text = out.str();
  CHECK(text.find("\"version\": 3,\n  \"components\": [\n    {\n      \"polygon\": [\n") !=
        std::string::npos);
  std::istringstream in(text);
  std::vector<Points2> holes;
  std::vector<PolygonWithHoles> parts;
  CHECK(read_polygon_json(in, "p.json", &holes, &parts) == P);
  REQUIRE(holes.size() == 1);
  CHECK(holes[0] == H);
  REQUIRE(parts.size() == 2);
  CHECK(parts[0].outer == R);
  CHECK(parts[0].holes.empty());
  CHECK(parts[1].holes.at(0) == H);
  std::ostringstream again;
  write_polygon_json(again, P, holes, parts);
  CHECK(again.str() == text);
}

TEST_CASE("polygon JSON of several parts: never silently dropped, malformed names the path") {
  const std::string two =
      R"({"version": 3, "components": [{"polygon": [[0, 0], [1, 0], [0, 1]]},
                                       {"polygon": [[5, 0], [6, 0], [5, 1]]}]})";
  std::vector<Points2> holes;
  const auto message = [&](const std::string& text, std::vector<PolygonWithHoles>* parts) {
    return test::format_error_message([&] {
      std::istringstream in(text);
      read_polygon_json(in, "p.json", &holes, parts);
    });
  };
  CHECK_THAT(message(two, nullptr),
             Catch::Contains("p.json: components: this reader takes a shape of one part"));
  std::vector<PolygonWithHoles> parts;
  CHECK_THAT(message(R"({"version": 2, "components": []})", &parts),
             Catch::Contains("components: components need \"version\": 3"));
  CHECK_THAT(message(R"({"version": 3, "components": []})", &parts),
             Catch::Contains("components: no part"));
  CHECK_THAT(message(R"({"version": 3, "polygon": [], "components": [{}]})", &parts),
             Catch::Contains("no top-level"));
  CHECK_THAT(message(R"({"version": 3, "components": [{"polygon": [[0, 0], [1, "x"]]}]})", &parts),
             Catch::Contains("components[0].polygon[1][1]"));
  // One part in "components" needs no more_parts.
  std::istringstream one(
      R"({"version": 3, "components": [{"polygon": [[0, 0], [1, 0], [0, 1]]}]})");
  CHECK(read_polygon_json(one, "p.json").rows() == 3);
}
