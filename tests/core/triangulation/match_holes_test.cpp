// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/match_holes.h"

#include <catch2/catch.hpp>
#include <vector>

#include "core/errors.h"
#include "core/triangulation/holes_helpers.h"

namespace {

using morphkit::match_holes;
using morphkit::PolygonWithHoles;
using morphkit::test::square_loop;

TEST_CASE("match_holes: holes are matched by position in the outer loop's frame") {
  // Target: the source scaled by 3 and shifted, its holes listed in another order.
  const PolygonWithHoles P{
      square_loop(0, 0, 10, 10),
      {square_loop(1, 1, 2, 2), square_loop(7, 1, 9, 3), square_loop(4, 6, 6, 9)}};
  const PolygonWithHoles Q{
      square_loop(100, 0, 130, 30),
      {square_loop(112, 18, 118, 27), square_loop(103, 3, 106, 6), square_loop(121, 3, 127, 9)}};
  CHECK(match_holes(P, Q) == std::vector<int>{1, 2, 0});
  CHECK(match_holes(Q, P) == std::vector<int>{2, 0, 1});
}

TEST_CASE("match_holes: swapped holes of other sizes are matched back") {
  const PolygonWithHoles P{square_loop(0, 0, 10, 10),
                           {square_loop(4, 4, 6, 6), square_loop(1, 1, 9, 3)}};
  const PolygonWithHoles Q{square_loop(0, 0, 10, 10),
                           {square_loop(1, 1.5, 9, 2.5), square_loop(4.5, 4.5, 5.5, 5.5)}};
  CHECK(match_holes(P, Q) == std::vector<int>{1, 0});
}

TEST_CASE("match_holes: more than 8 holes are matched greedily, and counts must agree") {
  PolygonWithHoles P{square_loop(0, 0, 100, 10), {}}, Q = P;
  for (int k = 0; k < 10; ++k) {
    P.holes.push_back(square_loop(1 + 10 * k, 4, 3 + 10 * k, 6));
    Q.holes.insert(Q.holes.begin(), square_loop(1 + 10 * k, 4, 3 + 10 * k, 6));
  }
  const std::vector<int> perm = match_holes(P, Q);
  for (int k = 0; k < 10; ++k) CHECK(perm[k] == 9 - k);
  Q.holes.pop_back();
  CHECK_THROWS_AS(match_holes(P, Q), morphkit::InvalidInput);
}

}  // namespace
