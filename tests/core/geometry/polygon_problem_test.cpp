// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/polygon_problem.h"

#include <catch2/catch.hpp>
#include <string>

#include "core/errors.h"
#include "core/geometry/validate_polygon.h"
#include "core/posture/random.h"
#include "support/test_polygons.h"

using namespace morphkit;

namespace {

Points2 poly(std::initializer_list<double> xy) {
  Points2 P(static_cast<Eigen::Index>(xy.size() / 2), 2);
  Eigen::Index i = 0;
  for (auto it = xy.begin(); it != xy.end(); it += 2, ++i) P.row(i) << it[0], it[1];
  return P;
}

}  // namespace

TEST_CASE("polygon problem: none for simple polygons, one line for the rest", "[geometry]") {
  CHECK_FALSE(polygon_problem(poly({0, 0, 1, 0, 1, 1, 0, 1})));
  CHECK_FALSE(polygon_problem(poly({0, 0, 0, 1, 1, 1, 1, 0})));  // clockwise
  CHECK_FALSE(polygon_problem(poly({0, 0, 1, 0, 2, 0, 2, 1, 0, 1})));
  CHECK(polygon_problem(poly({0, 0, 1, 0})) ==
        std::string("polygon has 2 vertices (need at least 3)"));
  CHECK(polygon_problem(poly({0, 0, 1, 1, 2, 2})) ==
        std::string("polygon has zero area (all vertices collinear)"));
  CHECK(polygon_problem(poly({0, 0, 2, 2, 2, 0, 0, 2})) ==
        std::string("edges 0-1 and 2-3 intersect at (1, 1)"));
  CHECK(polygon_problem(poly({0, 0, 4, 0, 4, 4, 0, 0.5, 0, 4})).has_value());
}

TEST_CASE("polygon problem: the same verdict and message as validate_polygon", "[geometry]") {
  Random r(31);
  int simple = 0, not_simple = 0;
  for (int i = 0; i < 300; ++i) {
    // Small integer polygons: often self-intersecting, sometimes with repeated vertices.
    const int n = 3 + static_cast<int>(r.uniform() * 6);
    Points2 P(n, 2);
    for (int k = 0; k < n; ++k)
      P.row(k) << std::floor(r.uniform(0, 5)), std::floor(r.uniform(0, 5));
    std::string thrown;
    try {
      validate_polygon(P, "p");
    } catch (const InvalidInput& e) {
      thrown = e.what();
    }
    const std::optional<std::string> problem = polygon_problem(P);
    CHECK(problem.has_value() == !thrown.empty());
    if (problem) {
      CHECK(thrown == "p: " + *problem);
      ++not_simple;
    } else {
      ++simple;
    }
  }
  CHECK(simple > 10);
  CHECK(not_simple > 10);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    CHECK_FALSE(polygon_problem(test::random_star(40, seed)));
  }
}
