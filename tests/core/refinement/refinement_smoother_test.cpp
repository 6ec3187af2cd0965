// SPDX-License-Identifier: GPL-3.0-or-later
// Property tests of RefinementSmoother: smoothing, polishing and flips with smoothing, each
// alone, keep random valid compatible meshes valid after every application, move no input
// boundary vertex and never lower the smallest angle; so does improve_around().
#include "core/refinement/refinement_smoother.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/triangulation/check_compatible_mesh.h"
#include "refinement_cases.h"

namespace {

using morphkit::CompatibleMesh;
using morphkit::RefinementMesh;
using morphkit::RefinementSmoother;
using morphkit::test::MeshCase;

using morphkit::test::add_midpoints;
using morphkit::test::both_min;
using morphkit::test::require_valid;

std::vector<MeshCase> cases() { return morphkit::test::random_and_corpus_meshes(); }

TEST_CASE(
    "refinement_smoother: smoothing alone stays valid, moves no boundary vertex and never "
    "lowers either mesh's minimum angle") {
  int moves = 0;
  for (const MeshCase& c : cases()) {
    RefinementMesh m(c.mesh);
    RefinementSmoother smoother(m);
    // Interior vertices to smooth: insert a few (the corpus meshes have almost none).
    for (int step = 0; step < 6; ++step)
      m.insert_in_triangle((3 * step) % m.num_triangles(), {0.6, 0.2, 0.2});
    const CompatibleMesh start = m.mesh();
    for (int v = 0; v < m.num_vertices(); ++v) {
      const double s = m.min_angle(0), t = m.min_angle(1);
      moves += smoother.smooth_vertex(v);
      require_valid(m, c.name);
      REQUIRE(m.min_angle(0) >= s);
      REQUIRE(m.min_angle(1) >= t);
    }
    const CompatibleMesh end = m.mesh();
    for (int v = 0; v < end.num_input_vertices; ++v) {
      REQUIRE(end.source.row(v) == start.source.row(v));
      REQUIRE(end.target.row(v) == start.target.row(v));
    }
  }
  CHECK(moves > 0);
}

TEST_CASE(
    "refinement_smoother: polishing alone stays valid, keeps the boundary on the polygon and "
    "raises "
    "the polished mesh's minimum angle") {
  int kept = 0, slid = 0;
  for (const MeshCase& c : cases()) {
    RefinementMesh m(c.mesh);
    RefinementSmoother smoother(m);
    add_midpoints(m);
    for (int step = 0; step < 6; ++step)
      m.insert_in_triangle((3 * step) % m.num_triangles(), {0.6, 0.2, 0.2});
    const int inputs = m.num_vertices() - m.num_steiner();
    for (int side = 0; side < 2; ++side) {
      const CompatibleMesh start = m.mesh();
      const double before = m.min_angle(side), other = m.min_angle(1 - side);
      // The goal, else a little above the minimum (as refine_compatible_mesh() does).
      const bool polished = smoother.polish_interior(side, 30.0) ||
                            smoother.polish_interior(side, std::min(before + 0.5, 59.0));
      kept += polished;
      require_valid(m, c.name);
      const CompatibleMesh end = m.mesh();
      const Eigen::MatrixXd& was = side == 0 ? start.source : start.target;
      const Eigen::MatrixXd& is = side == 0 ? end.source : end.target;
      // Kept only with a higher minimum; the other mesh and every input vertex stay as they
      // were, and each boundary Steiner point stays on its input edge, in order.
      if (polished)
        REQUIRE(m.min_angle(side) > before);
      else
        REQUIRE(is == was);
      REQUIRE(m.min_angle(1 - side) == other);
      REQUIRE(((side == 0 ? end.target : end.source) == (side == 0 ? start.target : start.source)));
      const int n = static_cast<int>(end.boundary.size());
      for (int i = 0; i < n; ++i) {
        const int v = end.boundary[i];
        if (v < inputs) {
          REQUIRE(is.row(v) == was.row(v));
          continue;
        }
        int j = i, k = i;
        while (end.boundary[j] >= inputs) j = (j + n - 1) % n;
        while (end.boundary[k] >= inputs) k = (k + 1) % n;
        const Eigen::Vector2d a = is.row(end.boundary[j]), b = is.row(end.boundary[k]);
        const Eigen::Vector2d p = is.row(v), q = is.row(end.boundary[(i + 1) % n]);
        const double len2 = (b - a).squaredNorm();
        REQUIRE(std::abs((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) <= 1e-12 * len2);
        REQUIRE((p - a).dot(b - a) > 0.0);
        REQUIRE((q - p).dot(b - a) > 0.0);  // before the next boundary vertex along the edge
        slid += is.row(v) != was.row(v);
      }
    }
  }
  CHECK(kept > 10);
  CHECK(slid > 10);
}

TEST_CASE(
    "refinement_smoother: flips with smoothing stay valid and never lower the minimum angle") {
  for (const MeshCase& c : cases()) {
    RefinementMesh m(c.mesh);
    RefinementSmoother smoother(m);
    for (int step = 0; step < 6; ++step)
      m.insert_in_triangle((3 * step) % m.num_triangles(), {0.6, 0.2, 0.2});
    for (int t = 0; t < m.num_triangles(); ++t) {
      const double before = both_min(m);
      const auto tri = m.triangle(t);
      if (!smoother.try_flip_and_smooth(tri[0], tri[1])) continue;
      require_valid(m, c.name);
      REQUIRE(both_min(m) >= before);
    }
  }
}

TEST_CASE("refinement_smoother: improve_around stays valid and never lowers the minimum angle") {
  int moves = 0;
  for (const MeshCase& c : cases()) {
    RefinementMesh m(c.mesh);
    RefinementSmoother smoother(m);
    for (int step = 0; step < 4; ++step) {
      const int v = m.insert_in_triangle((5 * step) % m.num_triangles(), {0.7, 0.2, 0.1});
      if (v < 0) continue;
      const double before = both_min(m);
      int flips = 0, here = 0;
      smoother.improve_around(v, &flips, &here);
      moves += here;
      require_valid(m, c.name);
      REQUIRE(both_min(m) >= before);
    }
  }
  CHECK(moves > 0);
}

TEST_CASE(
    "refinement_smoother: polishing a region moves only its vertices, stays valid and raises "
    "the smallest angle of its triangles") {
  int kept = 0;
  for (const MeshCase& c : cases()) {
    RefinementMesh m(c.mesh);
    RefinementSmoother smoother(m);
    add_midpoints(m);
    for (int side = 0; side < 2; ++side) {
      // The vertices of the triangle with the smallest angle and their neighbours.
      int worst = 0;
      for (int t = 1; t < m.num_triangles(); ++t)
        if (m.triangle_min_angle(side, t) < m.triangle_min_angle(side, worst)) worst = t;
      std::vector<int> region;
      for (const int v : m.triangle(worst)) {
        region.push_back(v);
        for (const int u : m.neighbours(v)) region.push_back(u);
      }
      std::vector<char> in(m.num_vertices(), 0);
      for (const int v : region) in[v] = 1;
      const auto local_min = [&] {
        double lowest = 180.0;
        for (int t = 0; t < m.num_triangles(); ++t) {
          const auto& tri = m.triangle(t);
          if (in[tri[0]] || in[tri[1]] || in[tri[2]])
            lowest = std::min(lowest, m.triangle_min_angle(side, t));
        }
        return lowest;
      };
      const std::vector<morphkit::Vec2> was = m.positions(side);
      const double before = local_min();
      const bool moved = smoother.polish_interior(side, std::min(before + 5.0, 59.0), &region);
      require_valid(m, c.name);
      for (int v = 0; v < m.num_vertices(); ++v)
        if (!in[v]) REQUIRE(m.position(side, v) == was[v]);
      if (moved) REQUIRE(local_min() > before);
      if (!moved) REQUIRE(m.positions(side) == was);
      kept += moved;
    }
  }
  CHECK(kept > 10);
}

}  // namespace
