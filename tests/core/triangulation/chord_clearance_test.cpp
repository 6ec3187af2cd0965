// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/chord_clearance.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

using morphkit::chord_clearance;
using morphkit::Vec2;

TEST_CASE("chord_clearance: known distances relative to the chord's length", "[triangulation]") {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  // The diagonal 0-2 (length sqrt 2) passes sqrt(2) / 2 from vertices 1 and 3.
  CHECK(chord_clearance(square, square[0], square[2], 0, 2) == Approx(0.5));
  // Beyond the segment's end the distance is to that end: (2, 0) is 1 from (1, 0) on chord 0-1.
  const std::vector<Vec2> line{{0, 0}, {1, 0}, {2, 0}};
  CHECK(chord_clearance(line, line[0], line[1], 0, 1) == Approx(1.0));
  // A vertex on the chord has clearance 0; with every vertex skipped it is infinite.
  CHECK(chord_clearance(line, line[0], line[2], 0, 2) == 0.0);
  CHECK(std::isinf(chord_clearance({square[0], square[1]}, square[0], square[1], 0, 1)));
  // -1 skips nothing: the chord's own ends then count.
  CHECK(chord_clearance(square, square[0], square[2], -1, -1) == 0.0);
}

TEST_CASE("chord_clearance: invariant under similarity transforms", "[triangulation]") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<Vec2> pts(12);
    for (Vec2& p : pts) p = Vec2(u(rng), u(rng));
    const double angle = 3 * u(rng), scale = std::exp(4 * u(rng));
    const Vec2 shift(10 * u(rng), 10 * u(rng));
    std::vector<Vec2> moved;
    for (const Vec2& p : pts)
      moved.push_back(scale * Vec2(std::cos(angle) * p.x() - std::sin(angle) * p.y(),
                                   std::sin(angle) * p.x() + std::cos(angle) * p.y()) +
                      shift);
    const double c = chord_clearance(pts, pts[0], pts[5], 0, 5);
    INFO("trial " << trial);
    CHECK(c >= 0);
    CHECK(chord_clearance(moved, moved[0], moved[5], 0, 5) ==
          Approx(c).epsilon(1e-9).margin(1e-12));
    // The clearance is a minimum: it never grows when a vertex is added.
    pts.push_back(Vec2(u(rng), u(rng)));
    CHECK(chord_clearance(pts, pts[0], pts[5], 0, 5) <= c);
  }
}
