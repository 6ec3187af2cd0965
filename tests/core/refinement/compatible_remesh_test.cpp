// SPDX-License-Identifier: GPL-3.0-or-later
// remesh_compatible(): random and corpus meshes stay valid, edges end within the length bound,
// the input boundary vertices stay, the options hold, and the run is deterministic.
#include "core/refinement/compatible_remesh.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/triangulation/check_compatible_mesh.h"
#include "refinement_cases.h"

namespace {

using morphkit::CompatibleMesh;
using morphkit::CompatibleRemeshOptions;
using morphkit::RefinementMesh;

TEST_CASE("compatible_remesh: random and corpus meshes stay valid with their input vertices") {
  std::vector<morphkit::test::MeshCase> all = morphkit::test::random_meshes(30);
  for (auto& c : morphkit::test::corpus_meshes()) all.push_back(std::move(c));
  for (const auto& c : all) {
    RefinementMesh m(c.mesh);
    CompatibleRemeshOptions uniform;
    uniform.grading = 0.0;  // so that the length bound below is plain
    const auto r = morphkit::remesh_compatible(m, uniform);
    const CompatibleMesh out = m.mesh();
    const auto validity = morphkit::check_compatible_mesh(out);
    INFO(c.name << ": " << validity.problem);
    REQUIRE(validity.ok);
    REQUIRE(r.edge_length[0] > 0.0);
    REQUIRE(r.edge_length[1] > 0.0);
    for (int v = 0; v < c.mesh.num_input_vertices; ++v) {
      const bool boundary =
          std::find(c.mesh.boundary.begin(), c.mesh.boundary.end(), v) != c.mesh.boundary.end();
      if (!boundary) continue;  // interior input vertices are free to move
      REQUIRE(out.source.row(v) == c.mesh.source.row(v));
      REQUIRE(out.target.row(v) == c.mesh.target.row(v));
    }
    // The splits ran to their end in the last round (in the shared metric, the geometric mean
    // of the relative lengths); relaxation afterwards may stretch an edge, not to twice the bound.
    for (int t = 0; t < m.num_triangles(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = m.triangle(t)[k], b = m.triangle(t)[(k + 1) % 3];
        const double x = (m.position(0, a) - m.position(0, b)).norm() / r.edge_length[0];
        const double y = (m.position(1, a) - m.position(1, b)).norm() / r.edge_length[1];
        CHECK(std::sqrt(x * y) <= 2.0 * 4.0 / 3.0);
      }
  }
}

TEST_CASE("compatible_remesh: keep_boundary keeps the boundary, max_vertices caps the splits") {
  for (const auto& c : morphkit::test::random_meshes(10, 5)) {
    RefinementMesh m(c.mesh);
    CompatibleRemeshOptions o;
    o.keep_boundary = true;
    morphkit::remesh_compatible(m, o);
    REQUIRE(m.mesh().boundary == c.mesh.boundary);
    RefinementMesh capped(c.mesh);
    o.keep_boundary = false;
    o.max_vertices = capped.num_vertices() + 5;
    morphkit::remesh_compatible(capped, o);
    REQUIRE(capped.num_vertices() <= o.max_vertices);
  }
}

TEST_CASE("compatible_remesh: deterministic, bit for bit") {
  const auto c = morphkit::test::random_meshes(1, 77)[0];
  RefinementMesh a(c.mesh), b(c.mesh);
  morphkit::remesh_compatible(a);
  morphkit::remesh_compatible(b);
  const CompatibleMesh x = a.mesh(), y = b.mesh();
  REQUIRE(x.triangles == y.triangles);
  REQUIRE(x.source == y.source);
  REQUIRE(x.target == y.target);
}

}  // namespace
