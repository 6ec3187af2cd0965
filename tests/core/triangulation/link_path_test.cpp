// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/link_path.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/triangulation/check_helpers.h"
#include "core/triangulation/polygon_visibility.h"
#include "support/test_polygons.h"

namespace {

using morphkit::best_two_link_path;
using morphkit::find_link_path;
using morphkit::LinkPath;
using morphkit::PolygonVisibility;
using morphkit::Vec2;
using morphkit::test::points;
using morphkit::test::segment_inside;
using morphkit::test::segments_touch;

// Empty when the path from..bends..to lies inside P (every link) and does not cross itself.
std::string path_problem(const std::vector<Vec2>& P, int from, int to, const LinkPath& lp) {
  std::vector<Vec2> line{P[from]};
  line.insert(line.end(), lp.bends.begin(), lp.bends.end());
  line.push_back(P[to]);
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const int skip_a = i == 0 ? from : -1, skip_b = i + 2 == line.size() ? to : -1;
    if (!segment_inside(P, line[i], line[i + 1], skip_a, skip_b))
      return "link " + std::to_string(i) + " leaves the polygon";
    for (size_t j = i + 2; j + 1 < line.size(); ++j)
      if (segments_touch(line[i], line[i + 1], line[j], line[j + 1]))
        return "links " + std::to_string(i) + " and " + std::to_string(j) + " cross";
  }
  if (!(lp.quality > 0 && lp.quality <= M_PI)) return "quality " + std::to_string(lp.quality);
  return "";
}

}  // namespace

TEST_CASE("find_link_path: around the corner of an L takes one bend") {
  const std::vector<Vec2> ell =
      points(morphkit::test::polygon({0, 0, 3, 0, 3, 1, 1, 1, 1, 3, 0, 3}));
  const PolygonVisibility vis(ell);
  const LinkPath lp = find_link_path(ell, vis, 2, 4, 64);  // 2 does not see 4
  REQUIRE(lp.bends.size() == 1);
  CHECK(path_problem(ell, 2, 4, lp) == "");
  // The same as the best bend over the candidates both ends see.
  const LinkPath two = best_two_link_path(ell, vis, 2, 4, vis.candidates_visible_from_vertex(2),
                                          vis.candidates_visible_from_vertex(4));
  REQUIRE(two.found());
  CHECK(two.bends == lp.bends);
  CHECK(two.quality == lp.quality);
  // A bend needs two links.
  CHECK_FALSE(find_link_path(ell, vis, 2, 4, 1).found());
}

TEST_CASE(
    "find_link_path: paths in random polygons stay inside, are simple and have the fewest links") {
  int multi_bend = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const int n = 24 + static_cast<int>(seed % 5) * 12;
    const std::vector<Vec2> P = points(morphkit::test::random_spiral_or_comb(n, seed));
    const PolygonVisibility vis(P);
    for (int from = 0; from < n; from += 5) {
      const std::vector<int> seen = vis.visible_vertices(from);
      for (int to = from + 2; to < n; to += 7) {
        if (std::binary_search(seen.begin(), seen.end(), to)) continue;
        INFO("seed " << seed << ", n " << n << ", from " << from << " to " << to);
        const LinkPath lp = find_link_path(P, vis, from, to, 64);
        REQUIRE(lp.found());  // neighbouring triangles share a candidate: a path always exists
        CHECK(path_problem(P, from, to, lp) == "");
        const LinkPath two =
            best_two_link_path(P, vis, from, to, vis.candidates_visible_from_vertex(from),
                               vis.candidates_visible_from_vertex(to));
        if (lp.bends.size() == 1) {
          CHECK(two.found());
          continue;
        }
        ++multi_bend;
        CHECK_FALSE(two.found());  // no single candidate bend would do
        const int links = static_cast<int>(lp.bends.size()) + 1;
        CHECK_FALSE(find_link_path(P, vis, from, to, links - 1).found());
        CHECK(find_link_path(P, vis, from, to, links).bends.size() == lp.bends.size());
      }
    }
  }
  CHECK(multi_bend > 20);
}

TEST_CASE("best_two_link_path: its bend is a candidate both ends see, of the best quality") {
  auto has = [](const morphkit::CandidateBits& b, size_t i) {
    return ((b[i >> 6] >> (i & 63)) & 1u) != 0;
  };
  int found = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const int n = 10 + static_cast<int>(seed);
    const std::vector<Vec2> P = points(morphkit::test::random_spiky(n, seed));
    const PolygonVisibility vis(P);
    const auto& c = vis.candidates();
    for (int from = 0; from < n; from += 3) {
      const int to = (from + n / 2) % n;
      const auto sf = vis.candidates_visible_from_vertex(from);
      const auto st = vis.candidates_visible_from_vertex(to);
      const LinkPath lp = best_two_link_path(P, vis, from, to, sf, st);
      INFO("seed " << seed << ", from " << from << " to " << to);
      bool common = false;
      for (size_t j = 0; j < c.size(); ++j) common = common || (has(sf, j) && has(st, j));
      CHECK(lp.found() == common);
      if (!lp.found()) continue;
      ++found;
      REQUIRE(lp.bends.size() == 1);
      const size_t k = static_cast<size_t>(std::find(c.begin(), c.end(), lp.bends[0]) - c.begin());
      REQUIRE(k < c.size());
      CHECK(has(sf, k));
      CHECK(has(st, k));
      CHECK(path_problem(P, from, to, lp) == "");
      // Offered one common candidate at a time, none gives a better path.
      for (size_t j = 0; j < c.size(); ++j) {
        if (!has(sf, j) || !has(st, j)) continue;
        morphkit::CandidateBits only(sf.size(), 0);
        only[j >> 6] |= std::uint64_t{1} << (j & 63);
        CHECK(best_two_link_path(P, vis, from, to, only, st).quality <= lp.quality);
      }
    }
  }
  CHECK(found > 50);
}
