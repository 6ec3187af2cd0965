// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/cdt_cgal.h"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/triangulation/check_helpers.h"
#include "support/test_polygons.h"

namespace {

using morphkit::cdt_polygon;
using morphkit::InvalidInput;
using morphkit::Points2;
using morphkit::Triangles;
using morphkit::test::polygon;

// Twice the signed area of triangle f of F over the rows of V.
double area2(const Points2& V, const Triangles& F, Eigen::Index f) {
  return morphkit::test::orient(V, F(f, 0), F(f, 1), F(f, 2));
}

// > 0 when d is strictly inside the circumcircle of the counter-clockwise triangle (a, b, c).
double in_circle(const Eigen::RowVector2d& a, const Eigen::RowVector2d& b,
                 const Eigen::RowVector2d& c, const Eigen::RowVector2d& d) {
  const Eigen::RowVector2d p = a - d, q = b - d, r = c - d;
  return p.squaredNorm() * (q.x() * r.y() - q.y() * r.x()) -
         q.squaredNorm() * (p.x() * r.y() - p.y() * r.x()) +
         r.squaredNorm() * (p.x() * q.y() - p.y() * q.x());
}

// Empty when F is a constrained Delaunay triangulation of the counter-clockwise polygon V without
// new vertices: n - 2 positive triangles whose areas add up to the polygon's, every polygon edge
// used once in its own direction, every other edge twice in opposite directions, and every
// interior edge locally Delaunay (the opposite vertex not inside the other triangle's
// circumcircle, up to rounding).
std::string cdt_problem(const Points2& V, const Triangles& F) {
  const Eigen::Index n = V.rows();
  if (F.rows() != n - 2) return std::to_string(F.rows()) + " triangles";
  std::map<std::pair<int, int>, std::pair<Eigen::Index, int>> directed;  // edge -> (triangle, apex)
  double total = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= n) return "index out of range";
    if (!(area2(V, F, f) > 0)) return "triangle " + std::to_string(f) + " not counter-clockwise";
    total += area2(V, F, f);
    for (int k = 0; k < 3; ++k) {
      const std::pair<int, int> e{F(f, k), F(f, (k + 1) % 3)};
      if (!directed.emplace(e, std::make_pair(f, F(f, (k + 2) % 3))).second)
        return "edge used twice in one direction";
    }
  }
  if (std::abs(total - morphkit::signed_area2(V)) > 1e-9 * std::abs(total)) return "areas differ";
  const double scale = V.cwiseAbs().maxCoeff();
  for (const auto& [e, owner] : directed) {
    const bool boundary = (e.first + 1) % n == e.second;
    const auto twin = directed.find({e.second, e.first});
    if (boundary != (twin == directed.end()))
      return "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " misused";
    if (boundary) continue;
    const Eigen::Index f = owner.first;
    if (in_circle(V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2)), V.row(twin->second.second)) >
        1e-9 * std::pow(scale, 4))
      return "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " not Delaunay";
  }
  return "";
}

}  // namespace

TEST_CASE("cdt_polygon: a square and an L-shape (known triangles)") {
  const Points2 square = polygon({0, 0, 1, 0, 1, 1, 0, 1});
  const Triangles F = cdt_polygon(square);
  CHECK(cdt_problem(square, F) == "");
  // Every edge of the L's triangles is a polygon edge or one of its valid diagonals (0-2, 0-3,
  // 0-4, 1-3, 3-5): none cuts across the notch at the reflex corner 3.
  const Points2 ell = polygon({0, 0, 3, 0, 3, 1, 1, 1, 1, 3, 0, 3});
  const Triangles G = cdt_polygon(ell);
  CHECK(cdt_problem(ell, G) == "");
  for (Eigen::Index f = 0; f < G.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = G(f, k), b = G(f, (k + 1) % 3);
      INFO("edge " << a << "-" << b);
      CHECK(((a + 1) % 6 == b || (b + 1) % 6 == a || morphkit::test::is_valid_diagonal(ell, a, b)));
    }
  }
}

TEST_CASE("cdt_polygon: random polygons get a constrained Delaunay triangulation") {
  for (std::uint64_t seed = 0; seed < 150; ++seed) {
    const int n = 8 + static_cast<int>(seed % 70);
    const Points2 P = morphkit::test::random_polygon(n, seed);
    INFO("seed " << seed << ", n " << n);
    CHECK(cdt_problem(P, cdt_polygon(P)) == "");
  }
}

TEST_CASE("cdt_polygon: the result does not depend on where the polygon starts") {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const Points2 P = morphkit::test::random_star(30, seed);
    const int shift = static_cast<int>(seed % 29) + 1;
    const Triangles F = cdt_polygon(P);
    const Triangles G = cdt_polygon(morphkit::test::rotate_start(P, shift));
    // Both as sets of vertex triples in P's numbering, each starting at its smallest index.
    auto canonical = [&](const Triangles& T, int offset) {
      std::vector<std::array<int, 3>> out;
      for (Eigen::Index f = 0; f < T.rows(); ++f) {
        std::array<int, 3> t{};
        for (int k = 0; k < 3; ++k) t[k] = (T(f, k) + offset) % 30;
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        out.push_back(t);
      }
      std::sort(out.begin(), out.end());
      return out;
    };
    INFO("seed " << seed);
    CHECK(canonical(F, 0) == canonical(G, shift));
  }
}

TEST_CASE("cdt_polygon: what is not a simple polygon throws InvalidInput") {
  CHECK_THROWS_AS(cdt_polygon(polygon({0, 0, 1, 0})), InvalidInput);
  CHECK_THROWS_AS(cdt_polygon(polygon({0, 0, 2, 0, 2, 2, 2, 0, 0, 2})), InvalidInput);  // repeated
  CHECK_THROWS_AS(cdt_polygon(polygon({0, 0, 2, 0, 0, 2, 2, 2})), InvalidInput);        // bow tie
  // A notch whose tip (vertex 4) touches the bottom edge 0-1.
  CHECK_THROWS_AS(cdt_polygon(polygon({0, 0, 4, 0, 4, 3, 2.5, 3, 2, 0, 1.5, 3, 0, 3})),
                  InvalidInput);
}

TEST_CASE("cdt_domain: a square with a hole and a constraint segment") {
  morphkit::Points2 V(8, 2);
  V << 0, 0, 10, 0, 10, 10, 0, 10, 4, 4, 4, 6, 6, 6, 6, 4;
  const std::vector<std::vector<int>> loops{{0, 1, 2, 3}, {4, 5, 6, 7}};
  const morphkit::Triangles F = morphkit::cdt_domain(V, loops, {{{0, 4}}});
  // An annulus with 8 vertices and no new ones: V - E + F = 0 and E = 2 * 8 + ... gives F = 8.
  CHECK(F.rows() == 8);
  double area2 = 0.0;
  bool has_cut_edge = false;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const auto a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const double t = (b(0) - a(0)) * (c(1) - a(1)) - (b(1) - a(1)) * (c(0) - a(0));
    CHECK(t > 0.0);
    area2 += t;
    for (int k = 0; k < 3; ++k) {
      const int u = F(f, k), w = F(f, (k + 1) % 3);
      has_cut_edge = has_cut_edge || (std::min(u, w) == 0 && std::max(u, w) == 4);
    }
  }
  CHECK(area2 == Approx(2 * (100 - 4)));
  CHECK(has_cut_edge);
  // (0, 0)-(4, 6) and (0, 10)-(4, 4) cross at (10/3, 5).
  CHECK_THROWS_AS(morphkit::cdt_domain(V, loops, {{{0, 5}}, {{3, 4}}}), morphkit::InvalidInput);
}
