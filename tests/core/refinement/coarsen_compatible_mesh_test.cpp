// SPDX-License-Identifier: GPL-3.0-or-later
// coarsen_compatible_mesh(): on meshes with many more Steiner points than they need (refined,
// then subdivided), it removes points, keeps the meshes valid, each mesh at its floor, the input
// vertices in place and every edge under max_edge; it is deterministic.
#include "core/refinement/coarsen_compatible_mesh.h"

#include <algorithm>
#include <catch2/catch.hpp>

#include "core/refinement/compatible_refinement.h"
#include "core/refinement/subdivide_compatible_mesh.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "refinement_cases.h"

namespace {

using morphkit::CompatibleMesh;
using morphkit::RefinementMesh;

// Refined to 15 degrees by the local rounds alone, then subdivided: the same angles with four
// times the triangles.
CompatibleMesh over_refined(const CompatibleMesh& mesh) {
  morphkit::CompatibleRefinementOptions o;
  o.min_angle_deg = 15.0;
  o.coarsen = false;
  o.remesh = false;
  o.subdivisions = 0;
  o.max_iterations = 100;
  return morphkit::subdivide_compatible_mesh(morphkit::refine_compatible_mesh(mesh, o).mesh);
}

}  // namespace

TEST_CASE("coarsen_compatible_mesh: removes Steiner points, keeps validity, floors and inputs") {
  int removed = 0;
  for (const auto& c : morphkit::test::random_meshes(6, 5)) {
    const CompatibleMesh fine = over_refined(c.mesh);
    RefinementMesh m(fine);
    const std::array<double, 2> floor{std::min(15.0, m.min_angle(0)),
                                      std::min(15.0, m.min_angle(1))};
    const int steiner = m.num_steiner();
    const auto r = morphkit::coarsen_compatible_mesh(m, floor);
    INFO(c.name);
    const auto validity = morphkit::check_compatible_mesh(m.mesh());
    INFO(validity.problem);
    REQUIRE(validity.ok);
    REQUIRE(m.num_steiner() == steiner - r.collapses);
    REQUIRE(m.min_angle(0) >= floor[0]);
    REQUIRE(m.min_angle(1) >= floor[1]);
    const CompatibleMesh out = m.mesh();
    for (int v = 0; v < fine.num_input_vertices; ++v) {
      REQUIRE(out.source.row(v) == fine.source.row(v));
      REQUIRE(out.target.row(v) == fine.target.row(v));
    }
    removed += r.collapses;
  }
  // Four times the triangles the refined mesh needed: many of them can go.
  CHECK(removed > 30);
}

TEST_CASE("coarsen_compatible_mesh: max_edge holds and the result is deterministic") {
  for (const auto& c : morphkit::test::random_meshes(3, 11)) {
    const CompatibleMesh fine = over_refined(c.mesh);
    RefinementMesh probe(fine);
    const double limit = 1.5 * probe.longest_edge();
    RefinementMesh a(fine), b(fine);
    const std::array<double, 2> floor{0.0, 0.0};
    const auto ra = morphkit::coarsen_compatible_mesh(a, floor, limit);
    morphkit::coarsen_compatible_mesh(b, floor, limit);
    INFO(c.name);
    REQUIRE(ra.collapses > 0);
    REQUIRE(a.longest_edge() <= limit);
    REQUIRE(a.mesh().source == b.mesh().source);
    REQUIRE(a.mesh().target == b.mesh().target);
    REQUIRE(a.mesh().triangles == b.mesh().triangles);
  }
}
