// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/match_parts.h"

#include <catch2/catch.hpp>
#include <vector>

#include "core/errors.h"
#include "core/triangulation/holes_helpers.h"

namespace {

using morphkit::match_parts;
using morphkit::PolygonWithHoles;
using morphkit::test::square_loop;

TEST_CASE("match_parts: parts matched by position in the shape's frame, whatever the order") {
  const std::vector<PolygonWithHoles> P{
      {square_loop(0, 0, 1, 1), {}}, {square_loop(5, 0, 6, 1), {}}, {square_loop(0, 5, 1, 6), {}}};
  // The target: P scaled by 2 and moved, listed in another order.
  const std::vector<PolygonWithHoles> Q{{square_loop(110, 100, 112, 102), {}},
                                        {square_loop(100, 110, 102, 112), {}},
                                        {square_loop(100, 100, 102, 102), {}}};
  CHECK(match_parts(P, Q) == std::vector<int>{2, 0, 1});
}

TEST_CASE("match_parts: equal hole counts win over position") {
  // The part with a hole sits left in P but right in Q: it still goes with Q's holed part.
  const std::vector<PolygonWithHoles> P{{square_loop(0, 0, 3, 3), {square_loop(1, 1, 2, 2, true)}},
                                        {square_loop(5, 0, 8, 3), {}}};
  const std::vector<PolygonWithHoles> Q{{square_loop(0, 0, 3, 3), {}},
                                        {square_loop(5, 0, 8, 3), {square_loop(6, 1, 7, 2, true)}}};
  CHECK(match_parts(P, Q) == std::vector<int>{1, 0});
}

TEST_CASE("match_parts: size and roundness tell apart parts at one place") {
  // A large square and a small thin bar sharing a centroid; in Q listed the other way round.
  const std::vector<PolygonWithHoles> P{{square_loop(-2, -2, 2, 2), {}},
                                        {square_loop(4, -0.1, 8, 0.1), {}}};
  const std::vector<PolygonWithHoles> Q{{square_loop(4, -0.1, 8, 0.1), {}},
                                        {square_loop(-2, -2, 2, 2), {}}};
  CHECK(match_parts(P, Q) == std::vector<int>{1, 0});
  CHECK_THROWS_AS(match_parts(P, {Q[0]}), morphkit::InvalidInput);
}

}  // namespace
