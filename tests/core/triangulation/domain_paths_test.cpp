// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/domain_paths.h"

#include <catch2/catch.hpp>

#include "core/triangulation/holes_helpers.h"

namespace {

using morphkit::DomainPaths;
using morphkit::LoopDomain;
using morphkit::Points2;
using morphkit::Vec2;

// The polyline a, bends..., b is clear segment by segment.
bool clear_path(const LoopDomain& D, int a, const Points2& bends, int b) {
  Vec2 from = D.point(a);
  int from_vertex = a;
  for (Eigen::Index k = 0; k <= bends.rows(); ++k) {
    const bool last = k == bends.rows();
    const Vec2 to = last ? D.point(b) : Vec2(bends(k, 0), bends(k, 1));
    if (!D.clear(from, from_vertex, to, last ? b : -1)) return false;
    from = to;
    from_vertex = -1;
  }
  return true;
}

TEST_CASE("DomainPaths: a path around a hole in the way, with few bends") {
  // Outer [0, 10]^2, hole [3, 7] x [1, 9] (vertex 4 its top-left corner (3, 9)).
  Points2 V(8, 2);
  V.topRows(4) = morphkit::test::square_loop(0, 0, 10, 10);
  V.bottomRows(4) = morphkit::test::square_loop(3, 1, 7, 9, true);
  const LoopDomain D(V, {{0, 1, 2, 3}, {4, 5, 6, 7}});
  // Hole vertex 4 = (3, 9) to outer vertex 1 = (10, 0): the straight segment crosses the hole.
  REQUIRE_FALSE(D.clear(D.point(4), 4, D.point(1), 1));
  const auto bends = DomainPaths(D).path(4, 1);
  REQUIRE(bends);
  CHECK(bends->rows() >= 1);
  CHECK(bends->rows() <= 3);
  CHECK(clear_path(D, 4, *bends, 1));
}

TEST_CASE("DomainPaths: no path across a wall that closes a face") {
  // Two walls from hole [4, 6]^2 (vertices 4..7: (4, 6), (6, 6), (6, 4), (4, 4)) to the outer
  // square split the domain into two faces: one with the hole's top-right side, one with its
  // bottom-left side.
  Points2 V(8, 2);
  V.topRows(4) = morphkit::test::square_loop(0, 0, 10, 10);
  V.bottomRows(4) = morphkit::test::square_loop(4, 4, 6, 6, true);
  LoopDomain D(V, {{0, 1, 2, 3}, {4, 5, 6, 7}});
  D.add_wall_path(4, Points2(0, 2), 0);  // (4, 4) to (0, 0)
  D.add_wall_path(6, Points2(0, 2), 2);  // (6, 6) to (10, 10)
  const DomainPaths paths(D);
  CHECK_FALSE(paths.path(5, 1));            // (6, 6) and (10, 0): different faces
  const auto same_face = paths.path(7, 1);  // (4, 4) and (10, 0): one face
  REQUIRE(same_face);
  CHECK(clear_path(D, 7, *same_face, 1));
}

}  // namespace
