// SPDX-License-Identifier: GPL-3.0-or-later
// Refinement of meshes with holes (issue 22): hole loops are boundaries. RefinementMesh splits a
// hole edge into that hole's loop, subdivision splits every loop, and refine_compatible_mesh()
// keeps every loop in order, with hole Steiner points on their own straight loop segments.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/refinement/compatible_refinement.h"
#include "core/refinement/refinement_mesh.h"
#include "core/refinement/subdivide_compatible_mesh.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/compatible_triangulation_with_holes.h"
#include "core/triangulation/holes_helpers.h"
#include "core/triangulation/mesh_loops.h"

namespace {

using morphkit::CompatibleMesh;
using morphkit::Points2;
using morphkit::PolygonWithHoles;
using morphkit::RefinementMesh;

// A random shape with holes against a sheared and stretched copy (every loop mapped by one
// affine map, so the pair stays valid and refines quickly).
CompatibleMesh random_pair(std::uint64_t seed, const std::vector<int>& holes) {
  const PolygonWithHoles P = morphkit::test::random_shape_with_holes(seed, 9, holes);
  const auto map = [](const Points2& L) {
    Points2 M(L.rows(), 2);
    M.col(0) = 1.3 * L.col(0) + 0.3 * L.col(1);
    M.col(1) = 0.8 * L.col(1);
    return M;
  };
  PolygonWithHoles Q{map(P.outer), {}};
  for (const Points2& h : P.holes) Q.holes.push_back(map(h));
  return morphkit::compatible_triangulation_with_holes(P, Q);
}

// The input vertices of each loop, in loop order.
std::vector<std::vector<int>> input_loops(const CompatibleMesh& m) {
  std::vector<std::vector<int>> out;
  for (const auto& loop : morphkit::mesh_loops(m)) {
    std::vector<int>& inputs = out.emplace_back();
    for (const int v : loop)
      if (v < m.num_input_vertices) inputs.push_back(v);
  }
  return out;
}

// Every Steiner point of every loop lies on the straight segment between the input vertices
// before and after it on that loop, in both meshes (collinear up to rounding, strictly between).
void check_loop_steiner_points_on_segments(const CompatibleMesh& m) {
  for (const auto& loop : morphkit::mesh_loops(m)) {
    const int n = static_cast<int>(loop.size());
    for (int i = 0; i < n; ++i) {
      if (loop[i] < m.num_input_vertices) continue;
      int j = i, k = i;
      while (loop[j] >= m.num_input_vertices) j = (j + n - 1) % n;
      while (loop[k] >= m.num_input_vertices) k = (k + 1) % n;
      for (const auto* P : {&m.source, &m.target}) {
        const Eigen::RowVector2d a = P->row(loop[j]), b = P->row(loop[k]), p = P->row(loop[i]);
        const Eigen::RowVector2d ab = b - a, ap = p - a;
        const double cross = ab.x() * ap.y() - ab.y() * ap.x();
        INFO("loop vertex " << loop[i] << " between " << loop[j] << " and " << loop[k]);
        CHECK(std::abs(cross) <= 1e-9 * ab.squaredNorm());
        CHECK(ap.dot(ab) > 0.0);
        CHECK(ap.dot(ab) < ab.squaredNorm());
      }
    }
  }
}

}  // namespace

TEST_CASE("RefinementMesh: a split hole edge joins that hole, and its point can go again") {
  const CompatibleMesh m = random_pair(5, {4, 5});
  RefinementMesh r(m);
  REQUIRE(r.loops().size() == 3);
  const int a = m.holes[1][0], b = m.holes[1][1];
  const auto before = r.boundary_neighbours(a);
  CHECK(before[1] == b);
  const int mid = r.split_edge(a, b);
  REQUIRE(mid >= 0);
  CHECK(r.is_boundary_vertex(mid));
  CHECK(r.boundary_neighbours(mid) == std::array<int, 2>{a, b});
  const CompatibleMesh split = r.mesh();
  REQUIRE(split.holes.size() == 2);
  CHECK(split.boundary == m.boundary);
  CHECK(split.holes[0] == m.holes[0]);
  std::vector<int> want = m.holes[1];
  want.insert(want.begin() + 1, mid);
  CHECK(split.holes[1] == want);
  const auto validity = morphkit::check_compatible_mesh(split);
  INFO(validity.problem);
  CHECK(validity.ok);
  // Contracting the hole's Steiner point onto a hole neighbour restores the hole loop.
  CHECK(r.try_collapse_keeping(mid, a, {0.0, 0.0}) >= 0);
  CHECK(r.mesh().holes[1] == m.holes[1]);
  CHECK(morphkit::check_compatible_mesh(r.mesh()).ok);
}

TEST_CASE("RefinementMesh: corner limits cover hole corners") {
  // A dart-shaped hole (clockwise) whose reflex vertex (5, 7) leaves the shape a corner of
  // 2 atan(3 / 4) = 73.74 degrees there, below the square's 90.
  Points2 dart(4, 2);
  dart << 2, 3, 5, 8, 8, 3, 5, 7;
  const PolygonWithHoles P{morphkit::test::square_loop(0, 0, 10, 10), {dart}};
  const RefinementMesh r(morphkit::compatible_triangulation_with_holes(P, P));
  const double expected = 2 * std::atan(0.75) * 180 / 3.14159265358979323846;
  CHECK(r.corner_limit(0) == Approx(expected));
  CHECK(r.corner_limit(1) == Approx(expected));
  CHECK(r.compatible_corner_limit() <= r.corner_limit(0));
}

TEST_CASE("subdivide_compatible_mesh: every loop, holes included, gets its midpoints") {
  const CompatibleMesh m = random_pair(9, {3, 4, 5});
  const CompatibleMesh s = morphkit::subdivide_compatible_mesh(m);
  const auto validity = morphkit::check_compatible_mesh(s);
  INFO(validity.problem);
  REQUIRE(validity.ok);
  REQUIRE(s.holes.size() == m.holes.size());
  const auto loops = morphkit::mesh_loops(m), split = morphkit::mesh_loops(s);
  for (std::size_t l = 0; l < loops.size(); ++l) {
    REQUIRE(split[l].size() == 2 * loops[l].size());
    for (std::size_t i = 0; i < loops[l].size(); ++i) CHECK(split[l][2 * i] == loops[l][i]);
  }
  check_loop_steiner_points_on_segments(s);
}

TEST_CASE("refine_compatible_mesh: random pairs with 1 to 3 holes keep every loop in order") {
  int met = 0;
  for (std::uint64_t seed = 21; seed <= 26; ++seed) {
    const std::vector<int> holes(1 + seed % 3, 4);
    const CompatibleMesh m = random_pair(seed, holes);
    morphkit::CompatibleRefinementOptions o;
    o.max_steiner = 300;
    const morphkit::CompatibleRefinementResult r = morphkit::refine_compatible_mesh(m, o);
    INFO("seed " << seed << ": " << r.stop_reason);
    const auto validity = morphkit::check_compatible_mesh(r.mesh);
    INFO(validity.problem);
    REQUIRE(validity.ok);  // the Euler characteristic 1 - #holes included
    REQUIRE(r.mesh.holes.size() == holes.size());
    CHECK(input_loops(r.mesh) == input_loops(m));
    CHECK(r.mesh.source.topRows(m.num_input_vertices) == m.source.topRows(m.num_input_vertices));
    CHECK(r.mesh.target.topRows(m.num_input_vertices) == m.target.topRows(m.num_input_vertices));
    check_loop_steiner_points_on_segments(r.mesh);
    met += r.target_met;
  }
  CHECK(met >= 3);  // the report part of this test: at least half reach their targets
}
