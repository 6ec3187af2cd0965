// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/compatible_triangulation_of_parts.h"

#include <catch2/catch.hpp>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/holes_helpers.h"
#include "core/triangulation/mesh_components.h"
#include "core/triangulation/mesh_loops.h"

namespace {

using morphkit::check_compatible_mesh;
using morphkit::compatible_triangulation_of_parts;
using morphkit::compatible_triangulation_with_holes;
using morphkit::CompatibleMesh;
using morphkit::InvalidInput;
using morphkit::Points2;
using morphkit::PolygonWithHoles;
using morphkit::test::euler_characteristic;
using morphkit::test::random_shape_of_parts;
using morphkit::test::square_loop;

// Every input loop of every part kept, in input order (edge-splitting points may lie between),
// at its input positions in both meshes, part by part.
void check_loops_kept(const std::vector<PolygonWithHoles>& P,
                      const std::vector<PolygonWithHoles>& Q, const CompatibleMesh& m) {
  std::vector<const Points2*> A, B;
  for (std::size_t k = 0; k < P.size(); ++k) {
    A.push_back(&P[k].outer);
    B.push_back(&Q[k].outer);
    for (std::size_t h = 0; h < P[k].holes.size(); ++h) {
      A.push_back(&P[k].holes[h]);
      B.push_back(&Q[k].holes[h]);
    }
  }
  const std::vector<std::vector<int>> loops = morphkit::mesh_loops(m);
  REQUIRE(loops.size() == A.size());
  int first = 0;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    std::vector<int> expected(static_cast<std::size_t>(A[l]->rows()));
    std::iota(expected.begin(), expected.end(), first);
    std::vector<int> inputs;
    for (const int v : loops[l]) {
      if (v < m.num_input_vertices) inputs.push_back(v);
    }
    CHECK(inputs == expected);
    CHECK(m.source.middleRows(first, A[l]->rows()) == *A[l]);
    CHECK(m.target.middleRows(first, B[l]->rows()) == *B[l]);
    first += static_cast<int>(A[l]->rows());
  }
  CHECK(m.num_input_vertices == first);
}

TEST_CASE("compatible_triangulation_of_parts: two discs against two squares") {
  const std::vector<PolygonWithHoles> squares{{square_loop(0, 0, 1, 1), {}},
                                              {square_loop(2, 0, 3, 1), {}}};
  std::vector<PolygonWithHoles> diamonds = squares;
  for (PolygonWithHoles& d : diamonds) d.outer.col(1) *= 2.0;
  const CompatibleMesh m = compatible_triangulation_of_parts(squares, diamonds);
  const auto v = check_compatible_mesh(m);
  INFO(v.problem);
  CHECK(v.ok);
  CHECK(euler_characteristic(m) == 2);
  CHECK(morphkit::mesh_components(m).size() == 2);
  check_loops_kept(squares, diamonds, m);
}

TEST_CASE("compatible_triangulation_of_parts: one part is compatible_triangulation_with_holes") {
  const std::vector<PolygonWithHoles> P{
      {square_loop(0, 0, 10, 10), {square_loop(3, 3, 7, 7, true)}}};
  std::vector<PolygonWithHoles> Q = P;
  Q[0].outer.col(0) *= 1.5;
  const CompatibleMesh a = compatible_triangulation_of_parts(P, Q);
  const CompatibleMesh b = compatible_triangulation_with_holes(P[0], Q[0]);
  CHECK(a.source == b.source);
  CHECK(a.target == b.target);
  CHECK(a.triangles == b.triangles);
  CHECK(a.holes == b.holes);
}

TEST_CASE("compatible_triangulation_of_parts: an island inside a hole is its own part") {
  const std::vector<PolygonWithHoles> P{
      {square_loop(0, 0, 10, 10), {square_loop(2, 2, 8, 8, true)}}, {square_loop(4, 4, 6, 6), {}}};
  std::vector<PolygonWithHoles> Q = P;
  Q[1].outer.col(0).array() += 1.0;  // the island moves within the hole
  const CompatibleMesh m = compatible_triangulation_of_parts(P, Q);
  const auto v = check_compatible_mesh(m);
  INFO(v.problem);
  CHECK(v.ok);
  CHECK(euler_characteristic(m) == 1);  // 2 parts - 1 hole
  check_loops_kept(P, Q, m);
}

TEST_CASE("compatible_triangulation_of_parts: 200 random pairs of 2 and 3 parts are valid") {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const int parts = 2 + static_cast<int>(seed % 2);
    const std::vector<std::vector<int>> sizes{{}, {3 + static_cast<int>(seed % 3)}, {3, 4}};
    const int outer = 5 + static_cast<int>(seed % 4);
    const auto P = random_shape_of_parts(2 * seed + 1, parts, outer, sizes);
    const auto Q = random_shape_of_parts(2 * seed + 2, parts, outer, sizes);
    CompatibleMesh m;
    try {
      m = compatible_triangulation_of_parts(P, Q);
    } catch (const std::exception& e) {
      FAIL("seed " << seed << ": " << e.what());
    }
    const auto v = check_compatible_mesh(m);
    INFO("seed " << seed << ": " << v.problem);
    REQUIRE(v.ok);
    int holes = 0;
    for (const PolygonWithHoles& part : P) holes += static_cast<int>(part.holes.size());
    REQUIRE(euler_characteristic(m) == parts - holes);
    REQUIRE(static_cast<int>(morphkit::mesh_components(m).size()) == parts);
    check_loops_kept(P, Q, m);
  }
}

TEST_CASE("compatible_triangulation_of_parts: mismatched or invalid inputs throw InvalidInput") {
  const std::vector<PolygonWithHoles> two{{square_loop(0, 0, 1, 1), {}},
                                          {square_loop(2, 0, 3, 1), {}}};
  const std::vector<PolygonWithHoles> one{{square_loop(0, 0, 1, 1), {}}};
  CHECK_THROWS_WITH(compatible_triangulation_of_parts(two, one),
                    Catch::Contains("source has 2 parts, target has 1"));
  std::vector<PolygonWithHoles> overlapping = two;
  overlapping[1].outer.col(0).array() -= 1.5;
  CHECK_THROWS_WITH(compatible_triangulation_of_parts(two, overlapping),
                    Catch::Contains("target: parts 0 and 1"));
  std::vector<PolygonWithHoles> holed = two;
  holed[1].holes.push_back(square_loop(2.4, 0.4, 2.6, 0.6, true));
  CHECK_THROWS_AS(compatible_triangulation_of_parts(two, holed), InvalidInput);
}

}  // namespace
