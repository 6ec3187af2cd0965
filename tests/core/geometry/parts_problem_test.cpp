// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/parts_problem.h"

#include <catch2/catch.hpp>
#include <vector>

#include "core/geometry/polygon_with_holes_problem.h"

namespace {

using morphkit::parts_problem;
using morphkit::Points2;
using morphkit::PolygonWithHoles;

Points2 square(double x0, double y0, double x1, double y1) {
  Points2 P(4, 2);
  P << x0, y0, x1, y0, x1, y1, x0, y1;
  return P;
}

TEST_CASE("parts_problem: disjoint parts and an island in a hole are valid") {
  CHECK_FALSE(parts_problem({{square(0, 0, 1, 1), {}}, {square(2, 0, 3, 1), {}}}));
  CHECK_FALSE(
      parts_problem({{square(0, 0, 10, 10), {square(2, 2, 8, 8)}}, {square(4, 4, 6, 6), {}}}));
  CHECK_FALSE(
      parts_problem({{square(4, 4, 6, 6), {}}, {square(0, 0, 10, 10), {square(2, 2, 8, 8)}}}));
}

TEST_CASE("parts_problem: one part is polygon_with_holes_problem") {
  const PolygonWithHoles bad{square(0, 0, 1, 1), {square(2, 2, 3, 3)}};
  CHECK(parts_problem({bad}) == morphkit::polygon_with_holes_problem(bad));
}

TEST_CASE("parts_problem: crossing, touching, overlapping and invalid parts") {
  CHECK(parts_problem({{square(0, 0, 2, 2), {}}, {square(1, 1, 3, 3), {}}}).value_or("") ==
        "parts 0 and 1 cross at (2, 1)");
  CHECK(parts_problem({{square(0, 0, 1, 1), {}}, {square(1, 0, 2, 1), {}}})->find("touch at") !=
        std::string::npos);
  CHECK(parts_problem({{square(0, 0, 10, 10), {}}, {square(4, 4, 6, 6), {}}}).value_or("") ==
        "part 1 overlaps part 0");
  CHECK(parts_problem({{square(0, 0, 10, 10), {square(2, 2, 5, 5)}}, {square(4, 4, 6, 6), {}}})
            .value_or("") == "part 1 overlaps part 0");
  CHECK(parts_problem({{square(0, 0, 1, 1), {}}, {square(2, 0, 3, 1), {square(5, 5, 6, 6)}}})
            .value_or("")
            .rfind("part 1: hole 0 is outside", 0) == 0);
}

}  // namespace
