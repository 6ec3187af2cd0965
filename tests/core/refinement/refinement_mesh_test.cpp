// SPDX-License-Identifier: GPL-3.0-or-later
// Property tests of RefinementMesh: each local operation alone (flip, split, insertion, vertex
// move, collapse) keeps random valid compatible meshes valid after every single application,
// and flips and collapses never lower the smallest angle; the compatible corner limit bounds
// them.
#include "core/refinement/refinement_mesh.h"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/refinement/compatible_refinement.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "refinement_cases.h"

namespace {

using morphkit::CompatibleMesh;
using morphkit::RefinementMesh;
using morphkit::test::MeshCase;

using morphkit::test::add_midpoints;
using morphkit::test::both_min;
using morphkit::test::require_valid;

std::vector<MeshCase> cases() { return morphkit::test::random_and_corpus_meshes(); }

TEST_CASE("refinement_mesh: flips alone stay valid and never lower the minimum angle") {
  int total = 0;
  for (const MeshCase& c : cases()) {
    RefinementMesh m(c.mesh);
    for (int t = 0; t < m.num_triangles(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const double before = both_min(m);
        const auto tri = m.triangle(t);
        if (!m.try_flip(tri[k], tri[(k + 1) % 3])) continue;
        ++total;
        require_valid(m, c.name);
        REQUIRE(both_min(m) >= before);
      }
    }
    const double before = both_min(m);
    m.flip_all();
    require_valid(m, c.name);
    REQUIRE(both_min(m) >= before);
  }
  CHECK(total > 0);
}

TEST_CASE("refinement_mesh: a flip needs a strictly convex quadrilateral in both meshes") {
  // Square 0..3 with diagonal 0-2; in the target vertex 2 is pushed in, so the quadrilateral is
  // reflex at 2 there and the other diagonal 1-3 would fold a triangle.
  morphkit::CompatibleMesh mesh;
  mesh.source.resize(4, 2);
  mesh.source << 0, 0, 1, 0, 1, 1, 0, 1;
  mesh.target.resize(4, 2);
  mesh.target << 0, 0, 1, 0, 0.3, 0.3, 0, 1;
  mesh.triangles.resize(2, 3);
  mesh.triangles << 0, 1, 2, 0, 2, 3;
  mesh.boundary = {0, 1, 2, 3};
  mesh.num_input_vertices = 4;
  RefinementMesh m(mesh);
  CHECK_FALSE(m.try_flip(0, 2));
  CHECK_FALSE(m.try_flip(0, 1));  // a boundary edge never flips
  require_valid(m, "square");
}

TEST_CASE("refinement_mesh: edge splits alone stay valid and keep the boundary in order") {
  for (const MeshCase& c : cases()) {
    RefinementMesh m(c.mesh);
    for (int step = 0; step < 12; ++step) {
      const auto tri = m.triangle((7 * step) % m.num_triangles());
      const int a = tri[step % 3], b = tri[(step + 1) % 3];
      const bool boundary = m.edge_triangles(a, b)[1] < 0 || m.edge_triangles(a, b)[0] < 0;
      const int before = static_cast<int>(m.mesh().boundary.size());
      const int count = m.num_vertices();
      const int v = m.split_edge(a, b);
      if (v < 0) {  // refused: a half of a sliver would round to a non-positive area
        REQUIRE(m.num_vertices() == count);
        continue;
      }
      REQUIRE(v == m.num_vertices() - 1);
      REQUIRE(m.is_boundary_vertex(v) == boundary);
      REQUIRE(static_cast<int>(m.mesh().boundary.size()) == before + (boundary ? 1 : 0));
      REQUIRE(m.position(0, v).isApprox(0.5 * (m.position(0, a) + m.position(0, b))));
      REQUIRE(m.position(1, v).isApprox(0.5 * (m.position(1, a) + m.position(1, b))));
      require_valid(m, c.name);
    }
  }
}

TEST_CASE("refinement_mesh: splitting a non-edge throws InvalidInput") {
  RefinementMesh m(morphkit::test::random_meshes(1).front().mesh);
  const auto tri = m.triangle(0);
  const std::vector<int> around = m.neighbours(tri[0]);
  int far = -1;
  for (int v = 0; v < m.num_vertices() && far < 0; ++v)
    if (v != tri[0] && !std::binary_search(around.begin(), around.end(), v)) far = v;
  if (far >= 0) CHECK_THROWS_AS(m.split_edge(tri[0], far), morphkit::InvalidInput);
}

TEST_CASE("refinement_mesh: insertions in triangles stay valid in both meshes") {
  for (const MeshCase& c : cases()) {
    RefinementMesh m(c.mesh);
    for (int step = 0; step < 10; ++step) {
      m.insert_in_triangle((5 * step) % m.num_triangles(), {0.2, 0.3, 0.5});
      require_valid(m, c.name);
    }
  }
}

TEST_CASE("refinement_mesh: an invalid mesh is refused with InvalidInput") {
  morphkit::CompatibleMesh mesh = morphkit::test::random_meshes(1).front().mesh;
  std::swap(mesh.triangles(0, 0), mesh.triangles(0, 1));  // flipped triangle
  CHECK_THROWS_AS(RefinementMesh(mesh), morphkit::InvalidInput);
}

TEST_CASE("refinement_mesh: the corner limit is the smallest boundary corner angle") {
  morphkit::CompatibleMesh mesh;
  mesh.source.resize(3, 2);
  mesh.source << 0, 0, 1, 0, 0, 1;
  mesh.target.resize(3, 2);
  mesh.target << 0, 0, 2, 0, 0, 1;
  mesh.triangles.resize(1, 3);
  mesh.triangles << 0, 1, 2;
  mesh.boundary = {0, 1, 2};
  mesh.num_input_vertices = 3;
  RefinementMesh m(mesh);
  CHECK(m.corner_limit(0) == Approx(45.0));
  CHECK(m.corner_limit(1) == Approx(std::atan2(1.0, 2.0) * 180.0 / morphkit::kPi));
  CHECK(m.corner_limit(0) == m.min_angle(0));
}

}  // namespace

namespace {

TEST_CASE("refinement_mesh: the compatible corner limit of one triangle pair") {
  // One triangle fills every corner (k = 1): the bound at a vertex is
  // min(A, B, (180 - A) / 2, (180 - B) / 2); the right-isosceles source and the 1:2 target
  // meet it at the target's 26.57-degree corner.
  morphkit::CompatibleMesh mesh;
  mesh.source.resize(3, 2);
  mesh.source << 0, 0, 1, 0, 0, 1;
  mesh.target.resize(3, 2);
  mesh.target << 0, 0, 2, 0, 0, 1;
  mesh.triangles.resize(1, 3);
  mesh.triangles << 0, 1, 2;
  mesh.boundary = {0, 1, 2};
  mesh.num_input_vertices = 3;
  RefinementMesh m(mesh);
  const double expected = std::atan2(1.0, 2.0) * 180.0 / morphkit::kPi;
  CHECK(m.compatible_corner_limit() == Approx(expected));
}

TEST_CASE("refinement_mesh: no compatible mesh beats its compatible corner limit") {
  // The limit bounds the smaller minimum angle of *every* compatible pair with these boundaries,
  // so of the input and of everything refinement makes of it; and it is at most either mesh's
  // own corner limit.
  for (const MeshCase& c : cases()) {
    RefinementMesh m(c.mesh);
    const double limit = m.compatible_corner_limit();
    INFO(c.name);
    REQUIRE(limit <= std::min(m.corner_limit(0), m.corner_limit(1)) + 1e-9);
    REQUIRE(both_min(m) <= limit + 1e-9);
    // Any refined mesh will do: a few rounds, no subdivision (the remeshed run still splits
    // boundary edges).
    morphkit::CompatibleRefinementOptions options;
    options.max_iterations = 20;
    options.subdivisions = 0;
    const auto r = morphkit::refine_compatible_mesh(c.mesh, options);
    RefinementMesh refined(r.mesh);
    REQUIRE(both_min(refined) <= limit + 1e-9);
    // Boundary splits add 180-degree corners, which never lower the limit below the input's.
    REQUIRE(refined.compatible_corner_limit() == Approx(limit).margin(1e-9));
  }
}

// Inserts eight points, then collapses every Steiner vertex it can, by try_collapse() or, with
// `short_edges`, by collapse_if() with an edge test that accepts everything (after checking
// that one refusing everything refuses the collapse); checks each collapse and that the input
// vertices stay. try_collapse() must also never lower the minimum angle. @return the collapses.
int collapse_each(const MeshCase& c, bool short_edges) {
  int collapses = 0;
  RefinementMesh m(c.mesh);
  for (int step = 0; step < 8; ++step)
    m.insert_in_triangle((3 * step) % m.num_triangles(), {0.6, 0.2, 0.2});
  const CompatibleMesh start = m.mesh();
  const auto any = [](int, int) { return true; };
  const auto none = [](int, int) { return false; };
  for (int v = m.num_vertices() - 1; v >= start.num_input_vertices; --v) {
    if (v >= m.num_vertices()) continue;
    for (const int u : m.neighbours(v)) {
      const double before = both_min(m);
      const int n = m.num_vertices(), t = m.num_triangles();
      if (short_edges) REQUIRE(m.collapse_if(v, u, none) == -1);
      const int w = short_edges ? m.collapse_if(v, u, any) : m.try_collapse(v, u);
      if (w < 0) {
        REQUIRE(m.num_vertices() == n);
        continue;
      }
      ++collapses;
      require_valid(m, c.name);
      REQUIRE(m.num_vertices() == n - 1);
      REQUIRE(m.num_triangles() == t - 2);
      if (!short_edges) REQUIRE(both_min(m) >= before);
      break;
    }
  }
  const CompatibleMesh end = m.mesh();
  for (int v = 0; v < start.num_input_vertices; ++v) {
    REQUIRE(end.source.row(v) == start.source.row(v));
    REQUIRE(end.target.row(v) == start.target.row(v));
  }
  return collapses;
}

TEST_CASE(
    "refinement_mesh: collapses alone stay valid, keep the input vertices and never "
    "lower the minimum angle") {
  int collapses = 0;
  for (const MeshCase& c : cases()) collapses += collapse_each(c, false);
  CHECK(collapses > 0);
}

TEST_CASE("refinement_mesh: guarded collapses stay valid and respect their edge test") {
  int collapses = 0;
  for (const MeshCase& c : cases()) collapses += collapse_each(c, true);
  CHECK(collapses > 0);
}

TEST_CASE("refinement_mesh: input and boundary vertices are never collapsed") {
  for (const MeshCase& c : cases()) {
    RefinementMesh m(c.mesh);
    for (int v = 0; v < m.num_vertices(); ++v) {
      if (v >= c.mesh.num_input_vertices && !m.is_boundary_vertex(v)) continue;
      for (const int u : m.neighbours(v)) REQUIRE(m.try_collapse(v, u) == -1);
    }
  }
}

}  // namespace

// The floor rule: each accepted contraction keeps every angle of both meshes at its floor, the
// mesh valid and the input vertices in place; a boundary Steiner point goes only along its edge
// (so the boundary keeps its shape) and only onto a boundary neighbour.
TEST_CASE("refinement_mesh: floor collapses keep the floors, the boundary and the input vertices") {
  int interior = 0, boundary = 0;
  for (const MeshCase& c : cases()) {
    RefinementMesh m(c.mesh);
    add_midpoints(m);  // boundary and interior Steiner points
    for (int step = 0; step < 4; ++step)
      m.insert_in_triangle((7 * step) % m.num_triangles(), {0.5, 0.3, 0.2});
    const CompatibleMesh start = m.mesh();
    for (int v = m.num_vertices() - 1; v >= start.num_input_vertices; --v) {
      if (v >= m.num_vertices()) continue;
      const std::array<double, 2> floor{0.5 * m.min_angle(0), 0.5 * m.min_angle(1)};
      const bool on_boundary = m.is_boundary_vertex(v);
      for (const int u : m.neighbours(v)) {
        const bool along = on_boundary && m.is_boundary_vertex(u) &&
                           (m.edge_triangles(v, u)[0] < 0) != (m.edge_triangles(v, u)[1] < 0);
        const int n = m.num_vertices();
        const int w = m.try_collapse_keeping(v, u, floor);
        if (w < 0) {
          REQUIRE(m.num_vertices() == n);
          continue;
        }
        INFO(c.name);
        REQUIRE((!on_boundary || along));
        (on_boundary ? boundary : interior) += 1;
        require_valid(m, c.name);
        REQUIRE(m.num_vertices() == n - 1);
        REQUIRE(m.min_angle(0) >= floor[0]);
        REQUIRE(m.min_angle(1) >= floor[1]);
        break;
      }
    }
    const CompatibleMesh end = m.mesh();
    for (int v = 0; v < start.num_input_vertices; ++v) {
      REQUIRE(end.source.row(v) == start.source.row(v));
      REQUIRE(end.target.row(v) == start.target.row(v));
    }
  }
  CHECK(interior > 0);
  CHECK(boundary > 0);
}

TEST_CASE("refinement_mesh: a floor above every angle refuses every collapse") {
  for (const MeshCase& c : cases()) {
    RefinementMesh m(c.mesh);
    add_midpoints(m);
    for (int v = c.mesh.num_input_vertices; v < m.num_vertices(); ++v)
      for (const int u : m.neighbours(v)) REQUIRE(m.try_collapse_keeping(v, u, {61.0, 61.0}) == -1);
  }
}

namespace {

TEST_CASE("refinement_mesh: vertex moves refuse folds and input boundary vertices") {
  int moved = 0;
  for (const MeshCase& c : morphkit::test::random_meshes(12, 9)) {
    RefinementMesh m(c.mesh);
    add_midpoints(m);
    for (int v = 0; v < m.num_vertices(); ++v) {
      for (int side = 0; side < 2; ++side) {
        const Eigen::Vector2d was = m.position(side, v);
        // Onto a neighbour: every triangle there but one degenerates or folds.
        const int u = m.neighbours(v).front();
        REQUIRE_FALSE(m.move_vertex(side, v, m.position(side, u)));
        REQUIRE(m.position(side, v) == was);
        // A tiny move keeps the ring positive, allowed for all but input boundary vertices.
        const bool fixed = m.is_boundary_vertex(v) && v < m.num_input_vertices();
        const Eigen::Vector2d nudged =
            m.is_boundary_vertex(v)
                ? was
                : Eigen::Vector2d(was + 1e-9 * m.longest_edge() * Eigen::Vector2d(1, 0));
        const bool ok = m.move_vertex(side, v, nudged);
        if (fixed) REQUIRE_FALSE(ok);
        moved += ok;
        require_valid(m, c.name);
      }
    }
    // set_positions() refuses a fold and a moved input boundary vertex, takes the same positions.
    std::vector<morphkit::Vec2> p = m.positions(0);
    REQUIRE(m.set_positions(0, p));
    const int b = m.boundary().front();
    p[b] += morphkit::Vec2(1e-9, 0);
    REQUIRE_FALSE(m.set_positions(0, p));
    p = m.positions(0);
    const auto& tri = m.triangle(0);
    p[tri[0]] = p[tri[1]];
    REQUIRE_FALSE(m.set_positions(0, p));
  }
  CHECK(moved > 0);
}

TEST_CASE("refinement_mesh: a flip with adaptation that does not pay off is undone exactly") {
  int kept = 0, undone = 0;
  for (const MeshCase& c : morphkit::test::random_meshes(12, 21)) {
    RefinementMesh m(c.mesh);
    add_midpoints(m);
    for (int t = 0; t < m.num_triangles(); ++t) {
      const CompatibleMesh before = m.mesh();
      const double angle = both_min(m);
      const auto tri = m.triangle(t);
      // The adaptation pulls the first vertex of the quad a little toward the second, where
      // allowed; the result is kept only when the angles improve.
      const bool flipped = m.try_flip_adapting(tri[0], tri[1], [&](const std::array<int, 4>& q) {
        for (int side = 0; side < 2; ++side) {
          const morphkit::Vec2 p = m.position(side, q[0]), r = m.position(side, q[1]);
          m.move_vertex(side, q[0], p + 0.05 * (r - p));
        }
      });
      require_valid(m, c.name);
      if (flipped) {
        ++kept;
        REQUIRE(both_min(m) >= angle);
        continue;
      }
      ++undone;
      const CompatibleMesh after = m.mesh();
      REQUIRE(after.triangles == before.triangles);
      REQUIRE(after.source == before.source);
      REQUIRE(after.target == before.target);
    }
  }
  CHECK(kept > 0);
  CHECK(undone > 0);
}

}  // namespace
