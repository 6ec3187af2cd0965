// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/compatible_triangulation_with_holes.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/holes_helpers.h"

namespace {

using morphkit::check_compatible_mesh;
using morphkit::compatible_triangulation_with_holes;
using morphkit::CompatibleCutStats;
using morphkit::CompatibleMesh;
using morphkit::InvalidInput;
using morphkit::Points2;
using morphkit::PolygonWithHoles;
using morphkit::test::euler_characteristic;
using morphkit::test::random_blob;
using morphkit::test::random_shape_with_holes;
using morphkit::test::square_loop;

// Every input loop kept, in input order (points splitting its edges may lie between), at its
// input positions in both meshes.
void check_loops_kept(const PolygonWithHoles& P, const PolygonWithHoles& Q,
                      const CompatibleMesh& m) {
  REQUIRE(m.holes.size() == P.holes.size());
  int first = 0;
  for (std::size_t l = 0; l <= P.holes.size(); ++l) {
    const Points2& A = l == 0 ? P.outer : P.holes[l - 1];
    const Points2& B = l == 0 ? Q.outer : Q.holes[l - 1];
    std::vector<int> expected(static_cast<std::size_t>(A.rows()));
    std::iota(expected.begin(), expected.end(), first);
    std::vector<int> inputs;
    for (const int v : l == 0 ? m.boundary : m.holes[l - 1]) {
      if (v < m.num_input_vertices) inputs.push_back(v);
    }
    CHECK(inputs == expected);
    CHECK(m.source.middleRows(first, A.rows()) == A);
    CHECK(m.target.middleRows(first, B.rows()) == B);
    first += static_cast<int>(A.rows());
  }
  CHECK(m.num_input_vertices == first);
}

TEST_CASE("compatible_triangulation_with_holes: a ring against a square frame") {
  const PolygonWithHoles frame{square_loop(0, 0, 10, 10), {square_loop(3, 3, 7, 7, true)}};
  std::mt19937_64 rng(7);
  const PolygonWithHoles ring{random_blob(rng, 8, 5, 5, 5, 0.99, false),
                              {random_blob(rng, 8, 5, 5, 2, 0.99, true)}};
  CompatibleCutStats cuts;
  PolygonWithHoles square_frame = frame;  // 8 vertices a loop, as the ring
  for (Points2* L : {&square_frame.outer, &square_frame.holes[0]}) {
    Points2 dense(8, 2);
    for (int k = 0; k < 8; ++k) {
      dense.row(k) = 0.5 * (L->row(k / 2) + L->row((k / 2 + k % 2) % 4));
    }
    *L = dense;
  }
  const CompatibleMesh m =
      compatible_triangulation_with_holes(square_frame, ring, {}, nullptr, &cuts);
  const auto v = check_compatible_mesh(m);
  INFO(v.problem);
  CHECK(v.ok);
  CHECK(euler_characteristic(m) == 0);
  CHECK(cuts.straight_cuts + cuts.link_cuts == 2);
  check_loops_kept(square_frame, ring, m);
}

TEST_CASE("compatible_triangulation_with_holes: no holes is compatible_triangulation") {
  const PolygonWithHoles a{square_loop(0, 0, 1, 1), {}}, b{square_loop(0, 0, 2, 1), {}};
  const CompatibleMesh m = compatible_triangulation_with_holes(a, b);
  CHECK(check_compatible_mesh(m).ok);
  CHECK(m.holes.empty());
  CHECK(euler_characteristic(m) == 1);
}

TEST_CASE("compatible_triangulation_with_holes: a straight cut blocked in the target bends") {
  // Source: the hole sits left, the cheapest cut goes straight left. Target: a second hole sits
  // exactly across that cut, so it must bend around it or go elsewhere.
  const PolygonWithHoles P{square_loop(0, 0, 10, 10),
                           {square_loop(1, 4, 2, 6, true), square_loop(6, 4, 8, 6, true)}};
  const PolygonWithHoles Q{square_loop(0, 0, 10, 10),
                           {square_loop(6, 4.5, 7, 5.5, true), square_loop(1, 1, 9, 3, true)}};
  const CompatibleMesh m = compatible_triangulation_with_holes(P, Q);
  const auto v = check_compatible_mesh(m);
  INFO(v.problem);
  CHECK(v.ok);
  CHECK(euler_characteristic(m) == -1);
  check_loops_kept(P, Q, m);
}

TEST_CASE("compatible_triangulation_with_holes: 1000 random pairs with 1 to 3 holes are valid") {
  int link_cuts = 0;
  for (std::uint64_t seed = 0; seed < 1000; ++seed) {
    const int holes = 1 + static_cast<int>(seed % 3);
    std::vector<int> sizes;
    for (int k = 0; k < holes; ++k) sizes.push_back(3 + static_cast<int>((seed / 3 + k) % 4));
    const int outer = 6 + static_cast<int>(seed % 7);
    const PolygonWithHoles P = random_shape_with_holes(2 * seed + 1, outer, sizes);
    const PolygonWithHoles Q = random_shape_with_holes(2 * seed + 2, outer, sizes);
    CompatibleCutStats cuts;
    CompatibleMesh m;
    try {
      m = compatible_triangulation_with_holes(P, Q, {}, nullptr, &cuts);
    } catch (const std::exception& e) {
      FAIL("seed " << seed << ": " << e.what());
    }
    const auto v = check_compatible_mesh(m);
    INFO("seed " << seed << ": " << v.problem);
    REQUIRE(v.ok);
    REQUIRE(euler_characteristic(m) == 1 - holes);
    REQUIRE(cuts.straight_cuts + cuts.link_cuts == 2 * holes);
    check_loops_kept(P, Q, m);
    link_cuts += cuts.link_cuts;
  }
  CHECK(link_cuts > 100);  // the generator makes straight cuts collide often
}

TEST_CASE("compatible_triangulation_with_holes: mismatched inputs throw InvalidInput") {
  const PolygonWithHoles one{square_loop(0, 0, 10, 10), {square_loop(3, 3, 7, 7, true)}};
  const PolygonWithHoles none{square_loop(0, 0, 10, 10), {}};
  CHECK_THROWS_WITH(compatible_triangulation_with_holes(one, none),
                    "source has 1 holes, target has 0");
  PolygonWithHoles flipped = one;
  flipped.holes[0] = square_loop(3, 3, 7, 7, false);
  CHECK_THROWS_WITH(compatible_triangulation_with_holes(one, flipped),
                    "hole 0 has opposite orientations in the source and the target");
  PolygonWithHoles outside = one;
  outside.holes[0].col(0).array() += 20.0;
  CHECK_THROWS_WITH(compatible_triangulation_with_holes(one, outside),
                    "target: hole 0 is outside the outer loop");
  CHECK_THROWS_AS(compatible_triangulation_with_holes(outside, one), InvalidInput);
}

}  // namespace
