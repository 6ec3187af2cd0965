// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/common_diagonal_splits.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/triangulation/check_helpers.h"
#include "core/triangulation/chord_clearance.h"
#include "support/test_polygons.h"

namespace {

using morphkit::common_diagonal_splits;
using morphkit::PairSplit;
using morphkit::Points2;
using morphkit::SteinerFreeTable;
using morphkit::SubPolygonPair;
using morphkit::test::points;

SubPolygonPair make_pair(const Points2& P, const Points2& Q, std::vector<int> ids = {}) {
  if (ids.empty())
    for (int i = 0; i < P.rows(); ++i) ids.push_back(i);
  return SubPolygonPair(points(P), points(Q), std::move(ids));
}

SteinerFreeTable table_of(const SubPolygonPair& pair) {
  std::vector<std::vector<int>> seen[2];
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < pair.size(); ++i) seen[s].push_back(pair.sight_lines(s, i));
  return SteinerFreeTable(pair.polygon(0), pair.polygon(1), seen[0], seen[1]);
}

// (min id, max id, score, solved) of each split: what does not depend on the local numbering.
std::vector<std::tuple<int, int, double, int>> by_ids(const SubPolygonPair& pair,
                                                      const std::vector<PairSplit>& splits) {
  std::vector<std::tuple<int, int, double, int>> out;
  for (const PairSplit& s : splits) {
    const auto key = pair.chord_key(s.a, s.b);
    out.emplace_back(key.first, key.second, s.score, s.solved);
  }
  return out;
}

}  // namespace

TEST_CASE("common_diagonal_splits: an L paired with itself splits at its reflex corner") {
  const Points2 ell = morphkit::test::polygon({0, 0, 3, 0, 3, 1, 1, 1, 1, 3, 0, 3});
  const SubPolygonPair pair = make_pair(ell, morphkit::test::transformed(ell, 10, 2, 5, 5));
  const std::vector<PairSplit> splits = common_diagonal_splits(pair, nullptr);
  std::set<std::pair<int, int>> chords;
  for (const PairSplit& s : splits) {
    chords.insert({s.a, s.b});
    CHECK(s.path_polygon == -1);
    CHECK(s.links == 1);
    CHECK(s.solved == 0);  // no table
  }
  // From the only reflex vertex 3 to every vertex it sees but its neighbours 2 and 4.
  CHECK(chords == std::set<std::pair<int, int>>{{0, 3}, {1, 3}, {3, 5}});
  // 0-3 halves the right angle at 0 (and the corner's 270 degrees). 1-3 makes atan(1/2) at both
  // ends but passes vertex 2 at 0.4 of its length, which caps its score; 3-5 is its mirror image.
  REQUIRE(splits.size() == 3);
  CHECK(splits[0].a == 0);
  CHECK(splits[0].b == 3);
  CHECK(splits[0].score == Approx(M_PI / 4));
  CHECK(splits[1].score == Approx(0.4));
  CHECK(splits[2].score == Approx(0.4));
}

TEST_CASE("common_diagonal_splits: none for the Fig. 3.1 hexagons") {
  const auto c = morphkit::test::corpus_case("fig31_hexagons");
  const SubPolygonPair pair = make_pair(c.source, c.target);
  CHECK(common_diagonal_splits(pair, nullptr).empty());
  const SteinerFreeTable table = table_of(pair);
  CHECK(common_diagonal_splits(pair, &table).empty());
}

TEST_CASE("common_diagonal_splits: random pairs give ranked valid diagonals of both polygons") {
  int total = 0;
  for (std::uint64_t seed = 0; seed < 80; ++seed) {
    const int n = 8 + static_cast<int>(seed % 40);
    const Points2 P = morphkit::test::random_polygon(n, 2 * seed),
                  Q = morphkit::test::random_polygon(n, 2 * seed + 1);
    const SubPolygonPair pair = make_pair(P, Q);
    const SteinerFreeTable table = table_of(pair);
    const std::vector<PairSplit> splits = common_diagonal_splits(pair, seed % 2 ? &table : nullptr);
    INFO("seed " << seed << ", n " << n);
    CHECK(splits.size() <= 16);
    for (size_t k = 0; k < splits.size(); ++k) {
      const PairSplit& s = splits[k];
      INFO("split " << s.a << "-" << s.b);
      ++total;
      CHECK(s.a < s.b);  // the end with the smaller id (here ids are the local indices)
      CHECK((pair.is_reflex(0, s.a) || pair.is_reflex(1, s.a) || pair.is_reflex(0, s.b) ||
             pair.is_reflex(1, s.b)));
      CHECK(s.score > morphkit::kMinSplitAngle);
      for (int side = 0; side < 2; ++side) {
        const auto& poly = pair.polygon(side);
        CHECK(s.score <= morphkit::chord_clearance(poly, poly[s.a], poly[s.b], s.a, s.b));
      }
      if (s.score > 1e-6) {  // not grazing a vertex: double precision decides
        CHECK(morphkit::test::is_valid_diagonal(P, s.a, s.b));
        CHECK(morphkit::test::is_valid_diagonal(Q, s.a, s.b));
      }
      if (seed % 2) {
        const int left = s.b - s.a + 1, right = n - (s.b - s.a) + 1;
        int solved = 0;
        if (table.solvable(s.a, s.b)) solved = std::max(solved, left);
        if (table.solvable(s.b, s.a)) solved = std::max(solved, right);
        CHECK(s.solved == solved);
      }
      if (k > 0) CHECK_FALSE(morphkit::ranks_before(s, splits[k - 1], pair));
    }
  }
  CHECK(total > 300);
}

TEST_CASE(
    "common_diagonal_splits: the same chords whichever polygon is the source or vertex first") {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const int n = 10 + static_cast<int>(seed % 30);
    const Points2 P = morphkit::test::random_polygon(n, 5 * seed),
                  Q = morphkit::test::random_polygon(n, 5 * seed + 2);
    const SubPolygonPair pq = make_pair(P, Q), qp = make_pair(Q, P);
    const int shift = 1 + static_cast<int>(seed) % (n - 1);
    std::vector<int> ids;
    for (int i = 0; i < n; ++i) ids.push_back((i + shift) % n);
    const SubPolygonPair moved = make_pair(morphkit::test::rotate_start(P, shift),
                                           morphkit::test::rotate_start(Q, shift), ids);
    auto splits = [](const SubPolygonPair& pair) {
      const SteinerFreeTable table = table_of(pair);
      return by_ids(pair, common_diagonal_splits(pair, &table));
    };
    const auto a = splits(pq);
    INFO("seed " << seed << ", n " << n);
    CHECK(splits(qp) == a);
    CHECK(splits(moved) == a);
  }
}
