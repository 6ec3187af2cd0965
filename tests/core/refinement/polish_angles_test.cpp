// SPDX-License-Identifier: GPL-3.0-or-later
// polish_angles(): joint Levenberg-Marquardt moves that lift the small angles of one mesh.
#include "core/refinement/polish_angles.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/errors.h"

namespace {

using morphkit::Vec2;
using Tris = std::vector<std::array<int, 3>>;

double min_angle(const Tris& tris, const std::vector<Vec2>& P) {
  double m = 180.0;
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) {
      const Vec2 u = P[t[(k + 1) % 3]] - P[t[k]], v = P[t[(k + 2) % 3]] - P[t[k]];
      m = std::min(m, std::atan2(std::abs(morphkit::cross2(u, v)), u.dot(v)) * 180.0 / M_PI);
    }
  }
  return m;
}

// A regular hexagon (vertices 1..6) fanned around vertex 0.
Tris hexagon_fan() {
  Tris t;
  for (int k = 0; k < 6; ++k) t.push_back({0, 1 + k, 1 + (k + 1) % 6});
  return t;
}

std::vector<Vec2> hexagon(const Vec2& centre) {
  std::vector<Vec2> P{centre};
  for (int k = 0; k < 6; ++k) P.emplace_back(std::cos(k * M_PI / 3.0), std::sin(k * M_PI / 3.0));
  return P;
}

}  // namespace

TEST_CASE("polish_angles: an off-centre fan vertex returns to the centre") {
  const Tris tris = hexagon_fan();
  const std::vector<Vec2> P = hexagon({0.55, 0.3});
  const std::vector<bool> movable{true, false, false, false, false, false, false};
  REQUIRE(min_angle(tris, P) < 30.0);
  const std::vector<Vec2> Q = morphkit::polish_angles(tris, P, movable, 59.9);
  CAPTURE(Q[0].x(), Q[0].y());
  // Only the equilateral fan has every angle at 60 degrees, so 59.9 holds near the centre only.
  CHECK(min_angle(tris, Q) > 59.9 - 1e-6);
  CHECK(Q[0].norm() < 5e-3);
  for (int v = 1; v < 7; ++v) CHECK(Q[v] == P[v]);  // fixed vertices keep their exact positions
}

TEST_CASE("polish_angles: several vertices lifted together on random jittered grids") {
  // A 6 x 6 grid of squares split into triangles, interior vertices jittered.
  const int n = 7;
  Tris tris;
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j, b = a + 1, c = a + n, d = c + 1;
      tris.push_back({a, b, d});
      tris.push_back({a, d, c});
    }
  }
  int lifted = 0, reached = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::vector<Vec2> P;
    std::vector<bool> movable;
    unsigned state = seed;
    auto uniform = [&state] {
      state = state * 1103515245u + 12345u;
      return ((state >> 8) & 0xffff) / 65536.0 - 0.5;
    };
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const bool inside = i > 0 && j > 0 && i + 1 < n && j + 1 < n;
        P.emplace_back(j + (inside ? 0.5 * uniform() : 0.0), i + (inside ? 0.5 * uniform() : 0.0));
        movable.push_back(inside);
      }
    }
    const double before = min_angle(tris, P);
    const std::vector<Vec2> Q = morphkit::polish_angles(tris, P, movable, 44.0);
    INFO("seed " << seed << ": " << before << " -> " << min_angle(tris, Q));
    // The unjittered grid has 45-degree angles, so the goal is reachable; least squares may stop
    // in a local minimum short of it, but never far below.
    CHECK(min_angle(tris, Q) > 39.0);
    lifted += min_angle(tris, Q) > before;
    reached += min_angle(tris, Q) > 44.0 - 0.1;  // the tail converges slowly: callers aim higher
    for (int v = 0; v < n * n; ++v)
      if (!movable[v]) CHECK(Q[v] == P[v]);
  }
  CHECK(lifted == 20);
  CHECK(reached >= 16);
}

TEST_CASE("polish_angles: angles already above the goal are left alone") {
  const Tris tris = hexagon_fan();
  const std::vector<Vec2> P = hexagon({0.05, 0.0});
  const std::vector<Vec2> Q =
      morphkit::polish_angles(tris, P, {true, false, false, false, false, false, false}, 40.0);
  CHECK(Q == P);
}

TEST_CASE("polish_angles: a sliding vertex moves only along its direction") {
  // Two triangles on the segment (-1, 0)-(1, 0) below the apex (0, 1); the point on the segment
  // slides along it. Both triangles have all angles of 45 degrees or more only at x = 0.
  const Tris tris{{0, 1, 3}, {1, 2, 3}};
  const std::vector<Vec2> P{{-1.0, 0.0}, {0.6, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
  const std::vector<bool> movable(4, false);
  const std::vector<Vec2> slide{Vec2::Zero(), {2.0, 0.0}, Vec2::Zero(), Vec2::Zero()};
  REQUIRE(min_angle(tris, P) < 30.0);
  const std::vector<Vec2> Q = morphkit::polish_angles(tris, P, movable, 44.9, 60, slide);
  CAPTURE(Q[1].x());
  CHECK(Q[1].y() == 0.0);  // exactly on the segment
  CHECK(std::abs(Q[1].x()) < 0.01);
  CHECK(min_angle(tris, Q) > 44.9 - 1e-6);
  for (const int v : {0, 2, 3}) CHECK(Q[v] == P[v]);
  // Without the direction it cannot move.
  CHECK(morphkit::polish_angles(tris, P, movable, 44.9) == P);
}

TEST_CASE("polish_angles: bad arguments throw InvalidInput") {
  const Tris tris = hexagon_fan();
  const std::vector<Vec2> P = hexagon({0.0, 0.0});
  const std::vector<bool> movable(7, true);
  CHECK_THROWS_AS(morphkit::polish_angles(tris, P, std::vector<bool>(6, true), 30.0),
                  morphkit::InvalidInput);
  CHECK_THROWS_AS(morphkit::polish_angles(tris, P, movable, 0.0), morphkit::InvalidInput);
  CHECK_THROWS_AS(morphkit::polish_angles(tris, P, movable, 60.0), morphkit::InvalidInput);
  CHECK_THROWS_AS(morphkit::polish_angles({{0, 1, 9}}, P, movable, 30.0), morphkit::InvalidInput);
  CHECK_THROWS_AS(morphkit::polish_angles(tris, P, movable, 30.0, 60, std::vector<Vec2>(6)),
                  morphkit::InvalidInput);
}
