// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/untangler.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/geometry/count_inverted_triangles.h"
#include "core/posture/random.h"

using namespace morphkit;

namespace {

// An n x n vertex grid of unit squares, two counter-clockwise triangles each.
void grid(int n, Points2& V, Triangles& F) {
  V.resize(n * n, 2);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) V.row(j * n + i) << i, j;
  F.resize(2 * (n - 1) * (n - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      F.row(f++) << a, a + 1, a + n + 1;
      F.row(f++) << a, a + n + 1, a + n;
    }
}

}  // namespace

TEST_CASE("untangler: a vertex pushed across its neighbours is untangled locally", "[deform]") {
  const int n = 9;
  Points2 rest;
  Triangles F;
  grid(n, rest, F);
  const Untangler untangler(rest, F);
  Random r(41);
  for (int trial = 0; trial < 10; ++trial) {
    Points2 V = rest;
    // A smooth bend of the whole grid, then one interior vertex pushed past its neighbour.
    for (Eigen::Index v = 0; v < V.rows(); ++v) V(v, 1) += 0.1 * std::sin(V(v, 0));
    const int i = 2 + static_cast<int>(r.uniform() * (n - 4)),
              j = 2 + static_cast<int>(r.uniform() * (n - 4));
    const int moved = j * n + i;
    V.row(moved) += Eigen::RowVector2d(r.uniform(1.3, 1.8), r.uniform(0.2, 0.6));
    const int before = count_inverted_triangles(V, F);
    REQUIRE(before > 0);
    const Points2 start = V;
    const UntangleResult result = untangler.untangle(V, Eigen::VectorXd::Zero(F.rows()));
    CHECK(count_inverted_triangles(V, F) == 0);
    CHECK(result.rounds >= 1);
    CHECK(result.rounds <= UntangleOptions{}.rounds);
    REQUIRE(result.released.size() == static_cast<std::size_t>(V.rows()));
    CHECK(result.released[moved]);
    int released = 0;
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
      released += result.released[v];
      // A vertex not released is exactly where it was.
      if (!result.released[v]) CHECK(V.row(v) == start.row(v));
      CHECK(std::isfinite(V(v, 0)));
    }
    CHECK(released < V.rows() / 2);  // local: the border and most of the grid stay fixed
  }
}

TEST_CASE("untangler: nothing runs without an inverted triangle or without rounds", "[deform]") {
  Points2 rest;
  Triangles F;
  grid(5, rest, F);
  const Untangler untangler(rest, F);
  Points2 V = 2.0 * rest;
  const UntangleResult none = untangler.untangle(V, Eigen::VectorXd::Zero(F.rows()));
  CHECK(none.rounds == 0);
  CHECK(V == 2.0 * rest);
  V.row(12) << 7, 4.5;  // the centre vertex (4, 4) past its right neighbour (6, 4)
  const Points2 folded = V;
  UntangleOptions off;
  off.rounds = 0;
  const UntangleResult skipped = untangler.untangle(V, Eigen::VectorXd::Zero(F.rows()), off);
  CHECK(skipped.rounds == 0);
  CHECK(V == folded);
  // Kernel moves alone (no ARAP iterations) still untangle a single folded vertex.
  UntangleOptions moves_only;
  moves_only.iterations = 0;
  untangler.untangle(V, Eigen::VectorXd::Zero(F.rows()), moves_only);
  CHECK(count_inverted_triangles(V, F) == 0);
}

TEST_CASE("untangler: bad input throws", "[deform]") {
  Points2 rest;
  Triangles F;
  grid(4, rest, F);
  Triangles flipped = F;
  flipped.row(0) << F(0, 0), F(0, 2), F(0, 1);
  CHECK_THROWS_AS(Untangler(rest, flipped), InvalidInput);
  CHECK_THROWS_AS(Untangler(rest, Triangles(0, 3)), InvalidInput);
  const Untangler untangler(rest, F);
  Points2 small = rest.topRows(5);
  CHECK_THROWS_AS(untangler.untangle(small, Eigen::VectorXd::Zero(F.rows())), InvalidInput);
  Points2 V = rest;
  CHECK_THROWS_AS(untangler.untangle(V, Eigen::VectorXd::Zero(3)), InvalidInput);
  UntangleOptions negative;
  negative.rounds = -1;
  CHECK_THROWS_AS(untangler.untangle(V, Eigen::VectorXd::Zero(F.rows()), negative), InvalidInput);
}
