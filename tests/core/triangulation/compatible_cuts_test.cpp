// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/compatible_cuts.h"

#include <catch2/catch.hpp>
#include <set>

#include "core/triangulation/holes_helpers.h"

namespace {

using morphkit::compatible_cuts;
using morphkit::CompatibleCutStats;
using morphkit::PolygonWithHoles;
using morphkit::test::square_loop;

TEST_CASE("compatible_cuts: same shape twice: straight cuts, two per hole, distinct ends") {
  const PolygonWithHoles S{square_loop(0, 0, 10, 10),
                           {square_loop(2, 2, 4, 4, true), square_loop(6, 6, 8, 8, true)}};
  CompatibleCutStats stats;
  const auto cuts = compatible_cuts(S, S, &stats);
  REQUIRE(cuts.size() == 4);
  CHECK(stats.straight_cuts == 4);
  CHECK(stats.cut_steiner == 0);
  std::set<int> ends;
  for (const auto& c : cuts) {
    CHECK(c.a >= 4);  // on a hole
    ends.insert(c.a);
    ends.insert(c.b);
  }
  CHECK(ends.size() == 8);
}

TEST_CASE("compatible_cuts: bends in one shape come with as many Steiner points in the other") {
  // The target's holes are swapped relative to the source, so straight cuts collide.
  const PolygonWithHoles P{square_loop(0, 0, 10, 10),
                           {square_loop(1, 4, 2, 6, true), square_loop(6, 4, 8, 6, true)}};
  const PolygonWithHoles Q{square_loop(0, 0, 10, 10),
                           {square_loop(8, 4.5, 9, 5.5, true), square_loop(1, 1, 7, 9, true)}};
  CompatibleCutStats stats;
  const auto cuts = compatible_cuts(P, Q, &stats);
  REQUIRE(cuts.size() == 4);
  int steiner = 0;
  for (const auto& c : cuts) {
    CHECK(c.source_path.rows() == c.target_path.rows());
    steiner += static_cast<int>(c.source_path.rows());
  }
  CHECK(steiner == stats.cut_steiner);
  CHECK(stats.link_cuts >= 1);
}

}  // namespace
