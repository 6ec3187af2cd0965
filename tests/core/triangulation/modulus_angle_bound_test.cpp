// SPDX-License-Identifier: GPL-3.0-or-later
// modulus_angle_bound() (core/triangulation/modulus_angle_bound.h): exact on rectangles, where
// the harmonic functions are linear; never below what a refined mesh actually reaches; the
// corpus sliver's known bound; bad input.
#include "core/triangulation/modulus_angle_bound.h"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <string>

#include "core/errors.h"
#include "core/refinement/compatible_refinement.h"
#include "core/refinement/subdivide_compatible_mesh.h"
#include "core/triangulation/check_helpers.h"
#include "core/triangulation/compatible_triangulation.h"
#include "core/triangulation/compatible_triangulation_of_parts.h"
#include "core/triangulation/mesh_quality.h"
#include "support/test_polygons.h"

namespace {

using morphkit::CompatibleMesh;
using morphkit::modulus_angle_bound;

// The unit square against the rectangle [0, k] x [0, 1] (corners in order), two triangles
// subdivided `levels` times.
CompatibleMesh square_and_rectangle(double k, int levels) {
  CompatibleMesh m;
  m.source.resize(4, 2);
  m.source << 0, 0, 1, 0, 1, 1, 0, 1;
  m.target.resize(4, 2);
  m.target << 0, 0, k, 0, k, 1, 0, 1;
  m.triangles.resize(2, 3);
  m.triangles << 0, 1, 2, 0, 2, 3;
  m.boundary = {0, 1, 2, 3};
  m.num_input_vertices = 4;
  for (int i = 0; i < levels; ++i) m = morphkit::subdivide_compatible_mesh(m);
  return m;
}

double min_angle(const CompatibleMesh& m) {
  return std::min(morphkit::angle_stats(m.source, m.triangles).min_angle,
                  morphkit::angle_stats(m.target, m.triangles).min_angle);
}

TEST_CASE("modulus_angle_bound: square onto a k-by-1 rectangle needs K = k exactly") {
  // Between opposite sides the harmonic function is linear, which the elements represent
  // exactly, so both brackets close: the conductances are k and 1 / k.
  double last_angle = 60.0;
  for (const double k : {2.0, 5.0, 20.0}) {
    for (const int levels : {0, 2}) {
      CAPTURE(k, levels);
      const auto b = modulus_angle_bound(square_and_rectangle(k, levels));
      CHECK(b.distortion == Approx(k).epsilon(1e-9));
      CHECK(b.vertices == std::array<int, 4>{0, 1, 2, 3});
      CHECK(b.angle_deg < last_angle + (levels == 2 ? 1e-9 : 0.0));
      last_angle = b.angle_deg;
    }
  }
  // A 20:1 stretch leaves less than 20 degrees to share; an equal pair is not restricted.
  CHECK(last_angle < 20.0);
  const auto same = modulus_angle_bound(square_and_rectangle(1.0, 1));
  CHECK(same.distortion == Approx(1.0).epsilon(1e-9));
  CHECK(same.angle_deg == 60.0);
}

TEST_CASE("modulus_angle_bound: no refined mesh reaches the bound of any other") {
  for (int i = 0; i < 6; ++i) {
    const int n = 8 + i;
    const std::uint64_t seed = 300 + 13 * static_cast<std::uint64_t>(i);
    CAPTURE(n, seed);
    const CompatibleMesh mesh = morphkit::compatible_triangulation(
        morphkit::test::random_polygon(n, seed), morphkit::test::random_polygon(n, seed + 1));
    morphkit::CompatibleRefinementOptions options;
    options.max_iterations = 15;
    options.min_angle_deg = 40;  // as high as the refinement gets
    options.subdivisions = 0;
    const CompatibleMesh refined = morphkit::refine_compatible_mesh(mesh, options).mesh;
    const auto coarse = modulus_angle_bound(mesh), fine = modulus_angle_bound(refined);
    CHECK(coarse.distortion >= 1.0);
    CHECK(min_angle(mesh) < coarse.angle_deg);
    CHECK(min_angle(refined) < coarse.angle_deg);
    CHECK(min_angle(mesh) < fine.angle_deg);
    CHECK(min_angle(refined) < fine.angle_deg);
  }
}

TEST_CASE("modulus_angle_bound: the corpus sliver cannot reach 6.5 degrees") {
  for (const auto& c :
       morphkit::test::read_corpus(std::string(MORPHKIT_TESTDATA_DIR) + "/polygons/corpus.txt")) {
    if (c.name != "sliver_vs_triangle") continue;
    const auto b = modulus_angle_bound(morphkit::compatible_triangulation(c.source, c.target));
    CHECK(b.distortion > 100.0);
    CHECK(b.angle_deg <= 6.5);
    return;
  }
  FAIL("no sliver_vs_triangle in the corpus");
}

TEST_CASE("modulus_angle_bound: bad input throws InvalidInput") {
  CompatibleMesh m = square_and_rectangle(2.0, 1);
  CompatibleMesh bad = m;
  bad.num_input_vertices = 33;
  CHECK_THROWS_AS(modulus_angle_bound(bad), morphkit::InvalidInput);
  bad = m;
  bad.target.conservativeResize(bad.target.rows() - 1, 2);
  CHECK_THROWS_AS(modulus_angle_bound(bad), morphkit::InvalidInput);
  bad = m;
  bad.triangles(0, 0) = static_cast<int>(m.source.rows());
  CHECK_THROWS_AS(modulus_angle_bound(bad), morphkit::InvalidInput);
  bad = m;
  bad.boundary.erase(std::find(bad.boundary.begin(), bad.boundary.end(), 2));
  CHECK_THROWS_AS(modulus_angle_bound(bad), morphkit::InvalidInput);
}

TEST_CASE("modulus_angle_bound: a mesh of several parts is refused, naming parts and holes") {
  morphkit::Points2 a(4, 2), b(4, 2), hole(4, 2);
  a << 0, 0, 2, 0, 2, 2, 0, 2;
  b << 4, 0, 8, 0, 8, 4, 4, 4;
  hole << 5, 1, 5, 3, 7, 3, 7, 1;  // clockwise, inside b
  const CompatibleMesh two =
      morphkit::compatible_triangulation_of_parts({{a, {}}, {b, {}}}, {{a, {}}, {b, {}}});
  CHECK_THROWS_WITH(
      modulus_angle_bound(two),
      Catch::Contains("simply-connected meshes only (this one has 2 parts, 0 holes)"));
  const CompatibleMesh with_hole =
      morphkit::compatible_triangulation_of_parts({{a, {}}, {b, {hole}}}, {{a, {}}, {b, {hole}}});
  CHECK_THROWS_WITH(modulus_angle_bound(with_hole),
                    Catch::Contains("(this one has 2 parts, 1 hole)"));
}

}  // namespace
