// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/validate_polygon.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/errors.h"
#include "support/test_polygons.h"

namespace {

using morphkit::InvalidInput;
using morphkit::Points2;
using morphkit::validate_polygon;

Points2 poly(const std::vector<double>& xy) {
  Points2 P(static_cast<Eigen::Index>(xy.size() / 2), 2);
  for (std::size_t i = 0; i < xy.size() / 2; ++i) {
    P(static_cast<Eigen::Index>(i), 0) = xy[2 * i];
    P(static_cast<Eigen::Index>(i), 1) = xy[2 * i + 1];
  }
  return P;
}

std::string message_of(const Points2& P, const std::string& name = "p.json") {
  try {
    validate_polygon(P, name);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

bool is_valid(const Points2& P) { return message_of(P).empty(); }

// Exact integer reference: do closed segments (edges i and j of P) meet where they must not?
long long orient_i(const std::vector<long long>& x, const std::vector<long long>& y, int a, int b,
                   int c) {
  return (x[b] - x[a]) * (y[c] - y[a]) - (y[b] - y[a]) * (x[c] - x[a]);
}

bool brute_force_simple(const std::vector<long long>& x, const std::vector<long long>& y) {
  const int n = static_cast<int>(x.size());
  auto sgn = [](long long v) { return (v > 0) - (v < 0); };
  auto on = [&](int a, int b, int p) {
    return std::min(x[a], x[b]) <= x[p] && x[p] <= std::max(x[a], x[b]) &&
           std::min(y[a], y[b]) <= y[p] && y[p] <= std::max(y[a], y[b]);
  };
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (x[i] == x[j] && y[i] == y[j]) return false;
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const int a = i, b = (i + 1) % n, c = j, d = (j + 1) % n;
      if (b == c || d == a) {
        const int v = b == c ? b : a;
        const int u = b == c ? a : b;
        const int w = b == c ? d : c;
        const long long dot = (x[u] - x[v]) * (x[w] - x[v]) + (y[u] - y[v]) * (y[w] - y[v]);
        if (orient_i(x, y, u, v, w) == 0 && dot > 0) return false;
        continue;
      }
      const int d1 = sgn(orient_i(x, y, c, d, a)), d2 = sgn(orient_i(x, y, c, d, b));
      const int d3 = sgn(orient_i(x, y, a, b, c)), d4 = sgn(orient_i(x, y, a, b, d));
      if (d1 * d2 < 0 && d3 * d4 < 0) return false;
      if ((d1 == 0 && on(c, d, a)) || (d2 == 0 && on(c, d, b)) || (d3 == 0 && on(a, b, c)) ||
          (d4 == 0 && on(a, b, d))) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

TEST_CASE("validate_polygon: accepts simple polygons of either orientation") {
  const Points2 square = poly({0, 0, 1, 0, 1, 1, 0, 1});
  CHECK(is_valid(square));
  CHECK(is_valid(square.colwise().reverse()));
  CHECK(is_valid(poly({0, 0, 1, 0, 0, 1})));
  // Collinear consecutive vertices that do not fold back are allowed.
  CHECK(is_valid(poly({0, 0, 1, 0, 2, 0, 2, 1, 0, 1})));
  // A comb-like shape where a notch comes very close to an edge without touching.
  CHECK(is_valid(poly({0, 0, 4, 0, 4, 3, 3, 3, 3, 1e-12, 2, 1e-12, 2, 3, 0, 3})));
}

TEST_CASE("validate_polygon: too few vertices") {
  CHECK(message_of(poly({0, 0, 1, 0}), "source.json") ==
        "source.json: polygon has 2 vertices (need at least 3)");
  CHECK(message_of(Points2(0, 2)) == "p.json: polygon has 0 vertices (need at least 3)");
}

TEST_CASE("validate_polygon: non-finite coordinates name the vertex") {
  Points2 P = poly({0, 0, 1, 0, 1, 1, 0, 1, -1, 0.5, -1, 0.2});
  P(5, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(message_of(P) == "p.json: vertex 5 has a non-finite coordinate");
  P(5, 1) = 0.2;
  P(2, 0) = std::numeric_limits<double>::infinity();
  CHECK(message_of(P) == "p.json: vertex 2 has a non-finite coordinate");
}

TEST_CASE("validate_polygon: repeated vertices name both indices and the point") {
  const Points2 P = poly({0, 0, 4, 0, 4, 4, 1, 2, 0, 4, -1, 3, -2, 2, -1, 1, 0, 1, 1, 2, -3, 1});
  CHECK(message_of(P) == "p.json: vertices 3 and 9 coincide at (1, 2)");
}

TEST_CASE("validate_polygon: zero area") {
  CHECK(message_of(poly({0, 0, 1, 1, 2, 2})) ==
        "p.json: polygon has zero area (all vertices collinear)");
  CHECK(message_of(poly({0, 0, 2, 0, 1, 0, 3, 0})) ==
        "p.json: polygon has zero area (all vertices collinear)");
}

TEST_CASE("validate_polygon: crossing edges are named by their vertex pairs") {
  // Bow tie: edges 0-1 and 2-3 cross at (0.5, 0.5).
  CHECK(message_of(poly({0, 0, 1, 1, 1, 0, 0, 1})) ==
        "p.json: edges 0-1 and 2-3 intersect at (0.5, 0.5)");
  // Edge 3-4 crosses the closing edge 5-0 and nothing else.
  CHECK(message_of(poly({0, 0, 4, 0, 4, 4, 1, 4, -1, 2, 0, 3.5})) ==
        "p.json: edges 3-4 and 5-0 intersect at (0, 3)");
}

TEST_CASE("validate_polygon: touching and overlapping count as intersecting") {
  // Vertex 4 lies on edge 0-1 (a notch reaching the bottom edge): edges 3-4 and 4-5 touch it.
  const std::string touch = message_of(poly({0, 0, 4, 0, 4, 3, 3, 3, 2, 0, 1, 3, 0, 3}));
  CHECK((touch == "p.json: edges 0-1 and 3-4 intersect at (2, 0)" ||
         touch == "p.json: edges 0-1 and 4-5 intersect at (2, 0)"));
  // Two vertices of a notch exactly on the bottom edge: collinear overlap of edge 4-5 with 0-1.
  CHECK(!is_valid(poly({0, 0, 4, 0, 4, 3, 3, 3, 3, 0, 2, 0, 2, 3, 0, 3})));
  // Non-adjacent edges touching at an endpoint only (vertex 3 on edge 0-1 from above).
  CHECK(!is_valid(poly({0, 0, 2, 0, 2, 2, 1, 0, 0, 2})));
  // Vertex 5 exactly on the vertical edge 1-2 (both of its edges touch it).
  const std::string vertical = message_of(poly({0, 0, 3, 0, 3, 3, 1, 3, 2, 2, 3, 1.5, 1, 1, 0, 1}));
  CHECK((vertical == "p.json: edges 1-2 and 4-5 intersect at (3, 1.5)" ||
         vertical == "p.json: edges 1-2 and 5-6 intersect at (3, 1.5)"));
}

TEST_CASE("validate_polygon: adjacent edges folding back over each other intersect") {
  // Edge 1-2 runs back over edge 0-1 (a spike of zero width); vertex 2 then also touches 0-1.
  const std::string fold = message_of(poly({0, 0, 3, 0, 1, 0, 1, 2}));
  CHECK((fold == "p.json: edges 0-1 and 1-2 intersect at (1, 0)" ||
         fold == "p.json: edges 0-1 and 2-3 intersect at (1, 0)"));
  // A triangle whose third vertex lies on the segment between the first two.
  CHECK(!is_valid(poly({0, 0, 2, 0, 1, 0, 1, 1})));
  // A zero-width spike sticking out of a square's right side.
  CHECK(!is_valid(poly({0, 0, 2, 0, 2, 1, 4, 1, 3, 1, 2, 2, 0, 2})));
}

TEST_CASE("validate_polygon: exact predicates separate near-degenerate cases") {
  // Vertex 2 is a hair above edge 0-1, so edge 1-2 runs back along it without touching: valid.
  const double h = std::ldexp(1.0, -50);
  CHECK(is_valid(poly({0, 0, 1, 1, 0.5, 0.5 + h, 0, 1})));
  // Exactly on it (0.5, 0.5 is on segment 0-1): folding back.
  CHECK(!is_valid(poly({0, 0, 1, 1, 0.5, 0.5, 0, 1})));
  // The same a few ulps from the line, far from the origin.
  const double big = 1e8;
  const double e = std::ldexp(1.0, -24);
  CHECK(is_valid(poly({big, big, big + 3, big + 1, big + 1.5, big + 0.5 + e, big + 1, big + 2})));
  CHECK(!is_valid(poly({big, big, big + 3, big + 1, big + 1.5, big + 0.5 - e, big + 1, big + 2})));
}

TEST_CASE("validate_polygon: agrees with a brute-force check on degenerate grid polygons") {
  std::mt19937_64 rng(20240611);
  int valid = 0;
  int invalid = 0;
  for (int it = 0; it < 40000; ++it) {
    const int n = 3 + static_cast<int>(rng() % 9);
    const long long g = 2 + static_cast<long long>(rng() % 6);
    std::vector<long long> x(n), y(n);
    Points2 P(n, 2);
    for (int i = 0; i < n; ++i) {
      x[i] = static_cast<long long>(rng() % g);
      y[i] = static_cast<long long>(rng() % g);
      // Scaled by a power of two and shifted by integers: still exact in double.
      P(i, 0) = 0.25 * static_cast<double>(x[i]) - 3.0;
      P(i, 1) = 0.25 * static_cast<double>(y[i]) + 7.0;
    }
    const bool expected = brute_force_simple(x, y);
    (expected ? valid : invalid)++;
    INFO("iteration " << it);
    REQUIRE(is_valid(P) == expected);
  }
  CHECK(valid > 1000);
}

TEST_CASE("validate_polygon: agrees with brute force on nearly simple star polygons") {
  std::mt19937_64 rng(7);
  int valid = 0;
  for (int it = 0; it < 20000; ++it) {
    const long long g = 4 + static_cast<long long>(rng() % 12);
    // Grid points sorted by angle around the origin form a simple star; then move up to two.
    std::vector<std::pair<long long, long long>> pts;
    const int m = 6 + static_cast<int>(rng() % 30);
    for (int i = 0; i < m; ++i) {
      const long long px = static_cast<long long>(rng() % (2 * g + 1)) - g;
      const long long py = static_cast<long long>(rng() % (2 * g + 1)) - g;
      if (px != 0 || py != 0) pts.emplace_back(px, py);
    }
    auto half = [](const std::pair<long long, long long>& p) {
      return p.second < 0 || (p.second == 0 && p.first < 0);
    };
    auto cross = [](const std::pair<long long, long long>& a,
                    const std::pair<long long, long long>& b) {
      return a.first * b.second - a.second * b.first;
    };
    std::sort(pts.begin(), pts.end(), [&](const auto& a, const auto& b) {
      if (half(a) != half(b)) return half(a) < half(b);
      return cross(a, b) > 0;
    });
    std::vector<long long> x, y;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (i > 0 && half(pts[i]) == half(pts[i - 1]) && cross(pts[i - 1], pts[i]) == 0) continue;
      x.push_back(pts[i].first);
      y.push_back(pts[i].second);
    }
    const int n = static_cast<int>(x.size());
    if (n < 3) continue;
    const int moves = static_cast<int>(rng() % 3);
    for (int k = 0; k < moves; ++k) {
      const int i = static_cast<int>(rng() % static_cast<unsigned>(n));
      x[i] = static_cast<long long>(rng() % (2 * g + 1)) - g;
      y[i] = static_cast<long long>(rng() % (2 * g + 1)) - g;
    }
    Points2 P(n, 2);
    for (int i = 0; i < n; ++i) {
      P(i, 0) = 0.5 * static_cast<double>(x[i]) + 1000.0;
      P(i, 1) = 0.5 * static_cast<double>(y[i]) - 17.0;
    }
    const bool expected = brute_force_simple(x, y);
    valid += expected;
    INFO("iteration " << it);
    REQUIRE(is_valid(P) == expected);
  }
  CHECK(valid > 2000);
}

TEST_CASE("validate_polygon: generated test polygons are simple and counter-clockwise") {
  for (int n : {8, 9, 12, 17, 24, 40, 64, 100, 173, 300}) {
    for (std::uint64_t seed = 0; seed < 1000; ++seed) {
      const Points2 P = morphkit::test::random_polygon(n, seed);
      INFO("n " << n << " seed " << seed);
      REQUIRE(P.rows() == n);
      REQUIRE(morphkit::signed_area2(P) > 0.0);
      REQUIRE(message_of(P) == "");
    }
  }
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    INFO("seed " << seed);
    REQUIRE(message_of(morphkit::test::random_star(2000, seed)) == "");
    REQUIRE(message_of(morphkit::test::random_spiky(2000, seed)) == "");
    REQUIRE(message_of(morphkit::test::random_spiral_or_comb(2000, seed)) == "");
  }
}

TEST_CASE("validate_polygon: 100k-vertex polygons validate quickly") {
  const auto start = std::chrono::steady_clock::now();
  const Points2 star = morphkit::test::random_star(100000, 1);
  CHECK(message_of(star) == "");
  // A sawtooth of long, nearly horizontal teeth closed by a wall on the left: every tooth edge
  // overlaps every other in x, which makes a sweep with a plain active list quadratic.
  const int teeth = 100000;
  Points2 saw(teeth + 2, 2);
  for (int i = 0; i < teeth; ++i) {
    saw(i, 0) = i % 2 == 0 ? 0.0 : 1000.0;
    saw(i, 1) = 0.5 * i;
  }
  saw(teeth, 0) = -1.0;
  saw(teeth, 1) = 0.5 * (teeth - 1);
  saw(teeth + 1, 0) = -1.0;
  saw(teeth + 1, 1) = 0.0;
  CHECK(message_of(saw) == "");
  Points2 broken = saw;
  broken(teeth / 2 + 1, 1) += 1.25;  // a tooth tip raised above the next tooth's tip
  CHECK(!is_valid(broken));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(seconds < 10.0);
}
