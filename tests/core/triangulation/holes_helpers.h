// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Header-only helpers for the tests of shapes with holes: seeded random polygons with holes
/// (holes near each other and near the outer loop) and a few fixed shapes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/geometry/polygon_with_holes.h"
#include "core/geometry/polygon_with_holes_problem.h"
#include "core/triangulation/compatible_mesh.h"

namespace morphkit::test {

/// Uniform double in [lo, hi) from the top 53 bits (the same on every platform).
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// n vertices at stratified angles around c, radius r times a random factor in [lo, 1],
/// counter-clockwise (clockwise if cw).
inline Points2 random_blob(std::mt19937_64& rng, int n, double cx, double cy, double r, double lo,
                           bool cw) {
  Points2 P(n, 2);
  const double phase = uniform(rng, 0.0, 6.283185307179586);
  for (int k = 0; k < n; ++k) {
    const double t = phase + 6.283185307179586 * (k + uniform(rng, 0.1, 0.9)) / n;
    const double rho = r * uniform(rng, lo, 1.0);
    P(cw ? n - 1 - k : k, 0) = cx + rho * std::cos(t);
    P(cw ? n - 1 - k : k, 1) = cy + rho * std::sin(t);
  }
  return P;
}

/// A valid polygon with holes: an outer blob of `outer` vertices (radius 0.7..1 about the
/// origin, counter-clockwise) and one hole per entry of `hole_sizes` with that many vertices
/// (radius 0.05..0.2, clockwise), centres anywhere within radius 0.7, so holes come close to
/// each other and to the outer loop. Rejection sampling on polygon_with_holes_problem().
inline PolygonWithHoles random_shape_with_holes(std::uint64_t seed, int outer,
                                                const std::vector<int>& hole_sizes) {
  std::mt19937_64 rng(seed);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    PolygonWithHoles S;
    S.outer = random_blob(rng, outer, 0.0, 0.0, 1.0, 0.7, false);
    for (const int n : hole_sizes) {
      const double rho = 0.7 * std::sqrt(uniform(rng, 0.0, 1.0));
      const double t = uniform(rng, 0.0, 6.283185307179586);
      S.holes.push_back(random_blob(rng, n, rho * std::cos(t), rho * std::sin(t),
                                    uniform(rng, 0.05, 0.2), 0.6, true));
    }
    if (!polygon_with_holes_problem(S)) return S;
  }
  throw std::runtime_error("random_shape_with_holes: no valid shape in 1000 attempts");
}

/// A valid shape of `parts` parts: part k is random_shape_with_holes(seed + k, outer,
/// hole_sizes[k % size]) moved to x = 2.6 k plus a random shift of up to 0.2 (parts at least
/// 0.2 apart, so cuts and matching meet close neighbours). Loop orientations as there.
inline std::vector<PolygonWithHoles> random_shape_of_parts(
    std::uint64_t seed, int parts, int outer, const std::vector<std::vector<int>>& hole_sizes) {
  std::mt19937_64 rng(seed);
  std::vector<PolygonWithHoles> out;
  for (int k = 0; k < parts; ++k) {
    PolygonWithHoles S =
        random_shape_with_holes(seed * 7919 + static_cast<std::uint64_t>(k), outer,
                                hole_sizes[static_cast<std::size_t>(k) % hole_sizes.size()]);
    const Eigen::RowVector2d shift(2.6 * k + uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2));
    S.outer.rowwise() += shift;
    for (Points2& h : S.holes) h.rowwise() += shift;
    out.push_back(std::move(S));
  }
  return out;
}

/// V - E + F of the triangles of m (1 for a disk, parts minus holes in general).
inline int euler_characteristic(const CompatibleMesh& m) {
  std::set<std::pair<int, int>> edges;
  for (Eigen::Index f = 0; f < m.triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = m.triangles(f, k), b = m.triangles(f, (k + 1) % 3);
      edges.emplace(std::min(a, b), std::max(a, b));
    }
  }
  return static_cast<int>(m.source.rows() - static_cast<Eigen::Index>(edges.size()) +
                          m.triangles.rows());
}

/// Axis-aligned square loop [x0, x1] x [y0, y1], counter-clockwise (clockwise if cw).
inline Points2 square_loop(double x0, double y0, double x1, double y1, bool cw = false) {
  Points2 P(4, 2);
  P << x0, y0, x1, y0, x1, y1, x0, y1;
  if (cw) P = P.colwise().reverse().eval();
  return P;
}

}  // namespace morphkit::test
