// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/mean_value_mapping.h"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "core/errors.h"

namespace {

using morphkit::map_interior_vertices;
using morphkit::Vec2;
using Tris = std::vector<std::array<int, 3>>;

// An m by m grid of squares over [0, 1]^2, each cut by a diagonal (both directions, by parity),
// inner vertices moved by up to a fifth of a cell (seeded), so that no triangle folds.
struct Grid {
  std::vector<Vec2> pos;
  Tris tris;
  std::vector<bool> interior;
  std::vector<int> boundary;  // counter-clockwise loop
};

Grid grid(int m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  Grid g;
  auto id = [m](int i, int j) { return i + (m + 1) * j; };
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= m; ++i) {
      const bool inner = i > 0 && i < m && j > 0 && j < m;
      g.pos.emplace_back((i + (inner ? jitter(rng) : 0)) / m, (j + (inner ? jitter(rng) : 0)) / m);
      g.interior.push_back(inner);
    }
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2) {
        g.tris.push_back({a, b, d});
        g.tris.push_back({b, c, d});
      } else {
        g.tris.push_back({a, b, c});
        g.tris.push_back({a, c, d});
      }
    }
  for (int i = 0; i < m; ++i) g.boundary.push_back(id(i, 0));
  for (int j = 0; j < m; ++j) g.boundary.push_back(id(m, j));
  for (int i = m; i > 0; --i) g.boundary.push_back(id(i, m));
  for (int j = m; j > 0; --j) g.boundary.push_back(id(0, j));
  return g;
}

}  // namespace

TEST_CASE("map_interior_vertices: the centre of a square lands on the mean of the target corners") {
  // The centre sees each side at 90 degrees from equal distances: all four weights are equal.
  const Tris tris{{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  const std::vector<Vec2> from{{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
  std::vector<Vec2> to{{0, 0}, {5, 1}, {4, 3}, {-1, 2}, {99, 99}};
  map_interior_vertices(tris, from, {false, false, false, false, true}, to);
  CHECK(to[4].x() == Approx(2.0));
  CHECK(to[4].y() == Approx(1.5));
}

TEST_CASE("map_interior_vertices: reproduces affine maps and keeps the boundary") {
  for (unsigned seed = 0; seed < 20; ++seed) {
    const Grid g = grid(3 + static_cast<int>(seed % 6), seed);
    std::mt19937 rng(seed + 1000);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    Eigen::Matrix2d A;
    A << u(rng), u(rng), u(rng), u(rng);
    const Vec2 shift(u(rng), u(rng));
    std::vector<Vec2> to(g.pos.size(), Vec2(7.0, 7.0));
    for (int v : g.boundary) to[v] = A * g.pos[v] + shift;
    const std::vector<Vec2> boundary_before = to;
    map_interior_vertices(g.tris, g.pos, g.interior, to);
    INFO("seed " << seed);
    for (size_t v = 0; v < to.size(); ++v) {
      if (!g.interior[v]) {
        CHECK(to[v] == boundary_before[v]);  // bit for bit
        continue;
      }
      CHECK((to[v] - (A * g.pos[v] + shift)).norm() < 1e-10);
    }
  }
}

TEST_CASE("map_interior_vertices: onto a convex boundary the triangulation does not fold") {
  for (unsigned seed = 0; seed < 30; ++seed) {
    const Grid g = grid(4 + static_cast<int>(seed % 5), seed);
    // The boundary loop onto an ellipse at random increasing angles (Floater 2003: no fold).
    std::mt19937 rng(seed + 77);
    std::uniform_real_distribution<double> step(0.2, 1.0);
    std::vector<double> angle{0};
    for (size_t k = 1; k < g.boundary.size(); ++k) angle.push_back(angle.back() + step(rng));
    const double total = angle.back() + step(rng);
    std::vector<Vec2> to(g.pos.size(), Vec2::Zero());
    for (size_t k = 0; k < g.boundary.size(); ++k) {
      const double a = 2 * M_PI * angle[k] / total;
      to[g.boundary[k]] = Vec2(4 * std::cos(a), std::sin(a));
    }
    map_interior_vertices(g.tris, g.pos, g.interior, to);
    INFO("seed " << seed);
    for (const auto& t : g.tris) CHECK(morphkit::orient2(to[t[0]], to[t[1]], to[t[2]]) > 0);
  }
}

TEST_CASE("map_interior_vertices: no interior vertex, or one without triangles") {
  const Tris tris{{0, 1, 2}};
  const std::vector<Vec2> from{{0, 0}, {1, 0}, {0, 1}, {5, 5}};
  std::vector<Vec2> to{{1, 1}, {2, 1}, {1, 3}, {8, 8}};
  const std::vector<Vec2> before = to;
  map_interior_vertices(tris, from, {false, false, false, false}, to);
  CHECK(to == before);
  CHECK_THROWS_AS(map_interior_vertices(tris, from, {false, false, false, true}, to),
                  morphkit::SolverError);
}
