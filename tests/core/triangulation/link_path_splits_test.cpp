// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/link_path_splits.h"

#include <catch2/catch.hpp>
#include <exception>
#include <string>
#include <vector>

#include "core/geometry/validate_polygon.h"
#include "core/triangulation/check_helpers.h"
#include "core/triangulation/common_diagonal_splits.h"
#include "support/test_polygons.h"

namespace {

using morphkit::link_path_splits;
using morphkit::PairSplit;
using morphkit::Points2;
using morphkit::SubPolygonPair;
using morphkit::Vec2;
using morphkit::test::points;

SubPolygonPair make_pair(const Points2& P, const Points2& Q) {
  std::vector<int> ids;
  for (int i = 0; i < P.rows(); ++i) ids.push_back(i);
  return SubPolygonPair(points(P), points(Q), ids);
}

// The two children of a split in polygon s: a..b then the Steiner points back, and b..a then the
// Steiner points forward.
std::vector<Vec2> child(const SubPolygonPair& pair, const PairSplit& split, int s, int side) {
  const auto& poly = pair.polygon(s);
  const int n = pair.size();
  const int from = side == 0 ? split.a : split.b, to = side == 0 ? split.b : split.a;
  std::vector<Vec2> out;
  for (int i = from;; i = (i + 1) % n) {
    out.push_back(poly[i]);
    if (i == to) break;
  }
  const auto& st = split.steiner[s];
  if (side == 0)
    out.insert(out.end(), st.rbegin(), st.rend());
  else
    out.insert(out.end(), st.begin(), st.end());
  return out;
}

// Empty when the split is what link_path_splits() promises: a chord of the straight polygon, a
// path inside the other, Steiner points on the chord at the path's length fractions, and children
// that are simple counter-clockwise polygons in both.
std::string split_problem(const SubPolygonPair& pair, const PairSplit& split) {
  const int path = split.path_polygon, straight = 1 - path;
  if (path != 0 && path != 1) return "no path polygon";
  const auto& x = pair.polygon(path);
  const auto& y = pair.polygon(straight);
  const auto& bends = split.steiner[path];
  if (bends.empty() || bends.size() != split.steiner[straight].size())
    return "Steiner point counts";
  if (split.links != static_cast<int>(bends.size()) + 1) return "links";
  std::vector<Vec2> line{x[split.a]};
  line.insert(line.end(), bends.begin(), bends.end());
  line.push_back(x[split.b]);
  double total = 0;
  for (size_t i = 0; i + 1 < line.size(); ++i) total += (line[i + 1] - line[i]).norm();
  double along = 0;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    if (!morphkit::test::segment_inside(x, line[i], line[i + 1], i == 0 ? split.a : -1,
                                        i + 2 == line.size() ? split.b : -1))
      return "link " + std::to_string(i) + " leaves the path polygon";
    if (i + 2 == line.size()) break;
    along += (line[i + 1] - line[i]).norm();
    const Vec2 expected = y[split.a] + along / total * (y[split.b] - y[split.a]);
    if ((split.steiner[straight][i] - expected).norm() > 1e-9 * (y[split.b] - y[split.a]).norm())
      return "Steiner point " + std::to_string(i) + " off the chord's fraction";
  }
  for (int s = 0; s < 2; ++s)
    for (int side = 0; side < 2; ++side) {
      const Points2 c = morphkit::test::matrix(child(pair, split, s, side));
      try {
        morphkit::validate_polygon(c, "child");
      } catch (const std::exception& e) {
        return e.what();
      }
      if (!(morphkit::signed_area2(c) > 0)) return "child not counter-clockwise";
    }
  if (!split.sure_progress) {
    const int n = pair.size();
    for (int side = 0; side < 2; ++side)
      if (static_cast<int>(child(pair, split, 0, side).size()) >= n)
        return "a child does not shrink";
  }
  return "";
}

}  // namespace

TEST_CASE("link_path_splits: the Fig. 3.1 hexagons split with one bend") {
  const auto c = morphkit::test::corpus_case("fig31_hexagons");
  const SubPolygonPair pair = make_pair(c.source, c.target);
  REQUIRE(morphkit::common_diagonal_splits(pair, nullptr).empty());
  const std::vector<PairSplit> splits = link_path_splits(pair, true);
  REQUIRE_FALSE(splits.empty());
  CHECK(splits[0].sure_progress);
  CHECK(splits[0].links == 2);
  for (const PairSplit& s : splits) {
    INFO("chord " << s.a << "-" << s.b << " straight in " << 1 - s.path_polygon);
    CHECK(split_problem(pair, s) == "");
    CHECK(s.score > morphkit::kMinSplitAngle);
  }
}

TEST_CASE("link_path_splits: random pairs give valid ranked splits") {
  int total = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const int n = 8 + static_cast<int>(seed % 25);
    const Points2 P = morphkit::test::random_polygon(n, 7 * seed);
    const Points2 Q = morphkit::test::random_spiral_or_comb(n, 7 * seed + 3);
    const SubPolygonPair pair = make_pair(P, Q);
    const bool judge = seed % 2 == 0;
    const std::vector<PairSplit> splits = link_path_splits(pair, judge);
    INFO("seed " << seed << ", n " << n);
    for (size_t k = 0; k < splits.size(); ++k) {
      const PairSplit& s = splits[k];
      INFO("chord " << s.a << "-" << s.b << " straight in " << 1 - s.path_polygon);
      ++total;
      CHECK(s.a < s.b);
      CHECK(s.score > morphkit::kMinSplitAngle);
      CHECK(split_problem(pair, s) == "");
      if (!judge) CHECK(s.solved == 0);
      // Ranked (judging re-ranks the first four, but only ever makes them better).
      if (k > 0) CHECK_FALSE(morphkit::ranks_before(s, splits[k - 1], pair));
    }
  }
  CHECK(total > 100);
}
