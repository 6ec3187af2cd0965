// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/polygon_with_holes_problem.h"

#include <catch2/catch.hpp>
#include <string>

#include "core/triangulation/holes_helpers.h"

namespace {

using morphkit::polygon_with_holes_problem;
using morphkit::PolygonWithHoles;
using morphkit::test::square_loop;

std::string problem(const PolygonWithHoles& S) {
  const auto p = polygon_with_holes_problem(S);
  return p ? *p : "";
}

TEST_CASE("polygon_with_holes_problem: valid shapes, either orientation of each loop") {
  PolygonWithHoles S{square_loop(0, 0, 10, 10), {square_loop(1, 1, 3, 3, true)}};
  CHECK(problem(S).empty());
  S.holes.push_back(square_loop(4, 4, 6, 9));  // counter-clockwise hole
  S.outer = square_loop(0, 0, 10, 10, true);   // clockwise outer loop
  CHECK(problem(S).empty());
  CHECK(problem(PolygonWithHoles{square_loop(0, 0, 1, 1), {}}).empty());
}

TEST_CASE("polygon_with_holes_problem: each bad case named") {
  const auto outer = square_loop(0, 0, 10, 10);
  CHECK(problem({outer, {square_loop(12, 1, 14, 3)}}) == "hole 0 is outside the outer loop");
  CHECK(problem({outer, {square_loop(8, 4, 12, 6)}}).find("hole 0 crosses the outer loop at") == 0);
  CHECK(problem({outer, {square_loop(5, 5, 10, 7)}}).find("hole 0 touches the outer loop at") == 0);
  CHECK(problem({outer, {square_loop(1, 1, 3, 3), square_loop(2, 2, 4, 4)}})
            .find("holes 0 and 1 cross at") == 0);
  CHECK(problem({outer, {square_loop(1, 1, 3, 3), square_loop(3, 1, 5, 3)}})
            .find("holes 0 and 1 touch at") == 0);
  CHECK(problem({outer, {square_loop(1, 1, 8, 8), square_loop(2, 2, 3, 3)}}) ==
        "hole 1 is inside hole 0");
  morphkit::Points2 bow(4, 2);
  bow << 1, 1, 3, 3, 3, 1, 1, 3;
  CHECK(problem({outer, {bow}}).find("hole 0: edges") == 0);
  CHECK(problem({bow, {}}).find("outer loop: edges") == 0);
}

TEST_CASE("polygon_with_holes_problem: random shapes with holes are valid, shifted ones not") {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    PolygonWithHoles S = morphkit::test::random_shape_with_holes(seed, 10, {4, 5, 3});
    REQUIRE(problem(S).empty());
    S.holes[1].col(0).array() += 5.0;  // far to the right: outside
    CHECK(problem(S) == "hole 1 is outside the outer loop");
  }
}

}  // namespace
