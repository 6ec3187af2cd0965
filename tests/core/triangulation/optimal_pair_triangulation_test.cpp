// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/optimal_pair_triangulation.h"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/check_helpers.h"
#include "support/test_polygons.h"

namespace {

using morphkit::optimal_pair_triangulation;
using morphkit::PolygonVisibility;
using morphkit::SteinerFreeTable;
using morphkit::Vec2;
using morphkit::test::pair_mesh;
using morphkit::test::points;
using Tris = std::vector<std::array<int, 3>>;

// Smallest angle over the triangles in both polygons (the test's own computation).
double smallest_angle(const std::vector<Vec2>& p, const std::vector<Vec2>& q, const Tris& tris) {
  double m = M_PI;
  for (const auto* poly : {&p, &q})
    for (const auto& t : tris)
      for (int k = 0; k < 3; ++k) {
        const Vec2 u = (*poly)[t[(k + 1) % 3]] - (*poly)[t[k]];
        const Vec2 v = (*poly)[t[(k + 2) % 3]] - (*poly)[t[k]];
        m = std::min(m, std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v)));
      }
  return m;
}

// Every triangulation of the n-gon 0..n-1 without new vertices (as index triples), by the apex of
// the triangle on each chord.
std::vector<Tris> all_triangulations(int i, int j) {
  if (j - i < 2) return {Tris{}};
  std::vector<Tris> out;
  for (int k = i + 1; k < j; ++k)
    for (const Tris& left : all_triangulations(i, k))
      for (const Tris& right : all_triangulations(k, j)) {
        Tris t = left;
        t.insert(t.end(), right.begin(), right.end());
        t.push_back({i, k, j});
        out.push_back(t);
      }
  return out;
}

bool valid(const std::vector<Vec2>& p, const std::vector<Vec2>& q, const Tris& tris) {
  return morphkit::check_compatible_mesh(pair_mesh(p, q, tris)).ok;
}

}  // namespace

TEST_CASE("SteinerFreeTable: known values of a square and a regular hexagon") {
  const std::vector<Vec2> square = points(morphkit::test::polygon({0, 0, 1, 0, 1, 1, 0, 1}));
  const PolygonVisibility vs(square);
  const SteinerFreeTable t(square, square, vs, vs);
  CHECK(t.size() == 4);
  CHECK(t.value(0, 1) == Approx(M_PI));      // an edge: nothing to triangulate
  CHECK(t.value(0, 2) == Approx(M_PI / 4));  // the half square 0, 1, 2
  CHECK(t.value(0, 3) == Approx(M_PI / 4));
  CHECK(t.triangles(0, 3).size() == 2);
  std::vector<Vec2> hexagon;
  for (int i = 0; i < 6; ++i) hexagon.emplace_back(std::cos(i * M_PI / 3), std::sin(i * M_PI / 3));
  const PolygonVisibility vh(hexagon);
  const SteinerFreeTable h(hexagon, hexagon, vh, vh);
  CHECK(h.value(0, 5) == Approx(M_PI / 6));  // every triangulation has a 30 degree corner
}

TEST_CASE("optimal_pair_triangulation: the Fig. 3.1 hexagons have no Steiner-free solution") {
  const auto c = morphkit::test::corpus_case("fig31_hexagons");
  const std::vector<Vec2> p = points(c.source), q = points(c.target);
  CHECK_FALSE(
      optimal_pair_triangulation(p, q, PolygonVisibility(p), PolygonVisibility(q)).has_value());
}

TEST_CASE("optimal_pair_triangulation: the best of all triangulations of small random pairs") {
  int solvable = 0, unsolvable = 0;
  for (std::uint64_t seed = 0; seed < 120; ++seed) {
    const int n = 5 + static_cast<int>(seed % 4);  // up to 132 triangulations each
    const std::vector<Vec2> p = points(morphkit::test::random_star(n, 2 * seed));
    const std::vector<Vec2> q = points(morphkit::test::random_star(n, 2 * seed + 1));
    double best = 0;
    for (const Tris& t : all_triangulations(0, n - 1))
      if (valid(p, q, t)) best = std::max(best, smallest_angle(p, q, t));
    const PolygonVisibility vp(p), vq(q);
    const auto found = optimal_pair_triangulation(p, q, vp, vq);
    const SteinerFreeTable table(p, q, vp, vq);
    INFO("seed " << seed << ", n " << n);
    REQUIRE(found.has_value() == (best > 0));
    if (!found) {
      ++unsolvable;
      CHECK(table.value(0, n - 1) == 0);
      continue;
    }
    ++solvable;
    CHECK(found->size() == static_cast<size_t>(n - 2));
    CHECK(valid(p, q, *found));
    CHECK(smallest_angle(p, q, *found) == Approx(best).margin(1e-12));
    CHECK(table.value(0, n - 1) == Approx(best).margin(1e-12));
  }
  CHECK(solvable > 20);
  CHECK(unsolvable > 0);
}

TEST_CASE("SteinerFreeTable: sub-polygon solutions of larger random pairs are valid") {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const int n = 12 + static_cast<int>(seed % 5) * 10;
    const morphkit::Points2 P = morphkit::test::random_polygon(n, seed);
    // The target: the source turned and stretched, so that both share every diagonal.
    const std::vector<Vec2> p = points(P);
    const std::vector<Vec2> q = points(morphkit::test::transformed(P, 25.0, 3.0, 1.0, -2.0));
    const PolygonVisibility vp(p), vq(q);
    const SteinerFreeTable table(p, q, vp, vq);
    std::vector<std::vector<int>> sp, sq;
    for (int i = 0; i < n; ++i)
      sp.push_back(vp.visible_vertices(i)), sq.push_back(vq.visible_vertices(i));
    const SteinerFreeTable same(p, q, sp, sq);
    INFO("seed " << seed << ", n " << n);
    REQUIRE(table.solvable(0, n - 1));  // a similar pair: any triangulation of p will do
    for (int i = 0; i < n; i += 3) {
      for (int len = 2; len < n; len += 4) {
        const int j = (i + len) % n;
        CHECK(table.value(i, j) == same.value(i, j));
        if (!table.solvable(i, j)) continue;
        // The sub-polygon i..j as a pair of its own.
        std::vector<Vec2> sub_p, sub_q;
        for (int k = 0; k <= len; ++k)
          sub_p.push_back(p[(i + k) % n]), sub_q.push_back(q[(i + k) % n]);
        Tris local;
        for (const auto& t : table.triangles(i, j)) {
          std::array<int, 3> u{};
          for (int k = 0; k < 3; ++k) u[k] = (t[k] - i + n) % n;
          local.push_back(u);
        }
        CHECK(local.size() == static_cast<size_t>(len - 1));
        CHECK(valid(sub_p, sub_q, local));
        CHECK(smallest_angle(sub_p, sub_q, local) == Approx(table.value(i, j)).margin(1e-12));
      }
    }
  }
}
