// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/pair_split.h"

#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "core/triangulation/check_helpers.h"

using morphkit::PairSplit;
using morphkit::ranks_before;
using morphkit::SubPolygonPair;

namespace {

const SubPolygonPair& hexagons() {
  static const SubPolygonPair pair(
      morphkit::test::points(morphkit::test::polygon({0, 0, 2, 0, 3, 1, 2, 2, 0, 2, -1, 1})),
      morphkit::test::points(morphkit::test::polygon({0, 0, 2, 0, 3, 1, 2, 2, 0, 2, -1, 1})),
      {50, 40, 30, 20, 10, 0});
  return pair;
}

PairSplit split(bool sure, int links, int solved, double score, int a, int b) {
  PairSplit s;
  s.sure_progress = sure, s.links = links, s.solved = solved, s.score = score, s.a = a, s.b = b;
  return s;
}

}  // namespace

TEST_CASE("ranks_before: progress, links, solved vertices, score, then chord ids",
          "[triangulation]") {
  const SubPolygonPair& p = hexagons();
  CHECK(ranks_before(split(true, 9, 0, 0.1, 0, 2), split(false, 1, 9, 1.0, 0, 2), p));
  CHECK(ranks_before(split(true, 1, 0, 0.1, 0, 2), split(true, 2, 9, 1.0, 0, 2), p));
  CHECK(ranks_before(split(true, 2, 6, 0.1, 0, 2), split(true, 2, 5, 1.0, 0, 2), p));
  CHECK(ranks_before(split(true, 2, 5, 0.2, 0, 2), split(true, 2, 5, 0.1, 0, 2), p));
  // Equal otherwise: the chord with the smaller (min id, max id) first. Chord 3-5 has ids
  // (0, 20), chord 0-2 has (30, 50).
  CHECK(ranks_before(split(true, 2, 5, 0.2, 3, 5), split(true, 2, 5, 0.2, 0, 2), p));
  CHECK_FALSE(ranks_before(split(true, 2, 5, 0.2, 0, 2), split(true, 2, 5, 0.2, 3, 5), p));
  // The same chord with its link path in the other polygon ties.
  PairSplit x = split(true, 2, 5, 0.2, 0, 2), y = x;
  x.path_polygon = 0, y.path_polygon = 1;
  CHECK_FALSE(ranks_before(x, y, p));
  CHECK_FALSE(ranks_before(y, x, p));
}

TEST_CASE("ranks_before: a strict weak order on random splits", "[triangulation]") {
  const SubPolygonPair& p = hexagons();
  std::mt19937 rng(4);
  auto any = [&] {
    const int a = static_cast<int>(rng() % 6);
    return split(rng() % 2, 1 + static_cast<int>(rng() % 3), static_cast<int>(rng() % 3),
                 0.1 * (rng() % 3), a, (a + 2 + static_cast<int>(rng() % 3)) % 6);
  };
  for (int trial = 0; trial < 3000; ++trial) {
    const PairSplit x = any(), y = any(), z = any();
    CHECK_FALSE(ranks_before(x, x, p));
    CHECK_FALSE((ranks_before(x, y, p) && ranks_before(y, x, p)));
    if (ranks_before(x, y, p) && ranks_before(y, z, p)) CHECK(ranks_before(x, z, p));
    // Incomparability is transitive too.
    const bool xy = !ranks_before(x, y, p) && !ranks_before(y, x, p);
    const bool yz = !ranks_before(y, z, p) && !ranks_before(z, y, p);
    if (xy && yz) CHECK((!ranks_before(x, z, p) && !ranks_before(z, x, p)));
  }
}
