// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/polygon_visibility.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "core/errors.h"
#include "core/triangulation/check_helpers.h"
#include "support/test_polygons.h"

namespace {

using morphkit::CandidateBits;
using morphkit::PolygonVisibility;
using morphkit::Vec2;
using morphkit::test::points;
using morphkit::test::polygon;
using morphkit::test::segment_inside;

bool bit(const CandidateBits& b, int i) { return (b[i >> 6] >> (i & 63)) & 1u; }

// The hexagonal L with its reflex corner at vertex 3 = (1, 1).
const std::vector<Vec2> kEll = points(polygon({0, 0, 3, 0, 3, 1, 1, 1, 1, 3, 0, 3}));

// Smallest distance from a vertex other than i and j to the segment i-j, over its length.
double clearance(const std::vector<Vec2>& P, int i, int j) {
  const Vec2 d = P[j] - P[i];
  double m = std::numeric_limits<double>::infinity();
  for (int k = 0; k < static_cast<int>(P.size()); ++k) {
    if (k == i || k == j) continue;
    const double t = std::clamp((P[k] - P[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    m = std::min(m, (P[k] - P[i] - t * d).norm());
  }
  return m / d.norm();
}

}  // namespace

TEST_CASE("PolygonVisibility: known sight lines of a convex polygon and of an L") {
  std::vector<Vec2> regular;
  for (int i = 0; i < 12; ++i) regular.emplace_back(std::cos(i * M_PI / 6), std::sin(i * M_PI / 6));
  const PolygonVisibility convex(regular);
  for (int v = 0; v < 12; ++v) {
    std::vector<int> others;
    for (int w = 0; w < 12; ++w)
      if (w != v) others.push_back(w);
    CHECK(convex.visible_vertices(v) == others);
  }
  const PolygonVisibility ell(kEll);
  CHECK(ell.visible_vertices(0) == std::vector<int>{1, 2, 3, 4, 5});
  CHECK(ell.visible_vertices(2) == std::vector<int>{0, 1, 3});  // 4 and 5 are behind the corner
  CHECK(ell.visible_vertices(3) == std::vector<int>{0, 1, 2, 4, 5});
  CHECK(ell.visible_vertices(4) == std::vector<int>{0, 3, 5});
}

TEST_CASE(
    "PolygonVisibility: sight lines agree with a brute-force diagonal test on random polygons") {
  int compared = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const int n = 8 + static_cast<int>(seed % 50);
    const morphkit::Points2 M = morphkit::test::random_polygon(n, seed);
    const std::vector<Vec2> P = points(M);
    const PolygonVisibility vis(P);
    for (int v = 0; v < n; ++v) {
      const std::vector<int> seen = vis.visible_vertices(v);
      CHECK(std::is_sorted(seen.begin(), seen.end()));
      for (int w = 0; w < n; ++w) {
        const bool sees = std::binary_search(seen.begin(), seen.end(), w);
        INFO("seed " << seed << ", n " << n << ", " << v << " sees " << w << ": " << sees);
        if (w == v) {
          CHECK_FALSE(sees);
        } else if ((v + 1) % n == w || (w + 1) % n == v) {
          CHECK(sees);                           // polygon edges are edges of the triangulation
        } else if (clearance(P, v, w) > 1e-6) {  // not grazing a vertex: the answer is clear
          CHECK(sees == morphkit::test::is_valid_diagonal(M, v, w));
          ++compared;
        }
      }
    }
  }
  CHECK(compared > 10000);
}

TEST_CASE("PolygonVisibility: candidates lie inside and every sight line to one stays inside") {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const int n = 8 + static_cast<int>(seed * 3 % 40);
    const std::vector<Vec2> P = points(morphkit::test::random_polygon(n, seed));
    const PolygonVisibility vis(P);
    const auto& c = vis.candidates();
    INFO("seed " << seed << ", n " << n);
    // 4 per triangle and the midpoint of each of the n - 3 interior edges.
    REQUIRE(static_cast<int>(c.size()) == 4 * (n - 2) + n - 3);
    for (const Vec2& p : c) CHECK(morphkit::test::inside_polygon(P, p));
    for (int v = 0; v < n; v += 3) {
      const CandidateBits seen = vis.candidates_visible_from_vertex(v);
      int count = 0;
      for (int k = 0; k < static_cast<int>(c.size()); ++k) {
        if (!bit(seen, k)) continue;
        ++count;
        INFO("vertex " << v << " to candidate " << k);
        CHECK(segment_inside(P, P[v], c[k], v, -1));
      }
      CHECK(count > 0);
    }
    for (int k = 0; k < static_cast<int>(c.size()); k += 7) {
      const CandidateBits seen = vis.candidates_visible_from_candidate(k);
      CHECK(bit(seen, k));
      for (int j = 0; j < static_cast<int>(c.size()); ++j) {
        if (j == k || !bit(seen, j)) continue;
        INFO("candidate " << k << " to candidate " << j);
        CHECK(segment_inside(P, c[k], c[j], -1, -1));
      }
    }
  }
}

TEST_CASE("PolygonVisibility: in a convex polygon everything sees every candidate") {
  std::vector<Vec2> convex;  // on an ellipse at uneven angles, so that no three points line up
  for (int i = 0; i < 9; ++i) {
    const double a = i * 2 * M_PI / 9 + 0.2 * std::sin(1.7 * i);
    convex.emplace_back(2 * std::cos(a), std::sin(a));
  }
  const PolygonVisibility vis(convex);
  const int count = static_cast<int>(vis.candidates().size());
  for (int v = 0; v < 9; ++v) {
    const CandidateBits seen = vis.candidates_visible_from_vertex(v);
    for (int k = 0; k < count; ++k) CHECK(bit(seen, k));
  }
  for (int k = 0; k < count; ++k) {
    const CandidateBits seen = vis.candidates_visible_from_candidate(k);
    for (int j = 0; j < count; ++j) CHECK(bit(seen, j));
  }
}

TEST_CASE("PolygonVisibility: a self-intersecting polygon throws InvalidInput") {
  CHECK_THROWS_AS(PolygonVisibility(points(polygon({0, 0, 2, 0, 0, 2, 2, 2}))),
                  morphkit::InvalidInput);
}
