// SPDX-License-Identifier: GPL-3.0-or-later
// subdivide_compatible_mesh() (core/refinement/subdivide_compatible_mesh.h) on random and corpus
// meshes: still valid, four similar triangles per triangle, the input vertices and the boundary
// order kept, layers copied.
#include "core/refinement/subdivide_compatible_mesh.h"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <utility>

#include "core/errors.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "refinement_cases.h"

namespace {

using morphkit::CompatibleMesh;
using morphkit::subdivide_compatible_mesh;
using morphkit::test::MeshCase;

// The three corner angles of triangle t of one mesh side, in radians, sorted.
std::array<double, 3> sorted_angles(const CompatibleMesh& m, int side, Eigen::Index t) {
  const auto& P = side == 0 ? m.source : m.target;
  std::array<double, 3> out{};
  for (int k = 0; k < 3; ++k) {
    const Eigen::RowVector2d a = P.row(m.triangles(t, k));
    const Eigen::RowVector2d u = P.row(m.triangles(t, (k + 1) % 3)) - a;
    const Eigen::RowVector2d v = P.row(m.triangles(t, (k + 2) % 3)) - a;
    out[k] = std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
  }
  std::sort(out.begin(), out.end());
  return out;
}

void require_subdivision(const MeshCase& c) {
  INFO(c.name);
  const CompatibleMesh& m = c.mesh;
  const CompatibleMesh s = subdivide_compatible_mesh(m);
  const auto validity = morphkit::check_compatible_mesh(s);
  INFO(validity.problem);
  REQUIRE(validity.ok);
  // #E = (3 #F + #boundary edges) / 2 for a disk.
  const long edges = (3 * m.triangles.rows() + static_cast<long>(m.boundary.size())) / 2;
  REQUIRE(s.source.rows() == m.source.rows() + edges);
  REQUIRE(s.triangles.rows() == 4 * m.triangles.rows());
  REQUIRE(s.num_input_vertices == m.num_input_vertices);
  REQUIRE(s.source.topRows(m.source.rows()) == m.source);
  REQUIRE(s.target.topRows(m.target.rows()) == m.target);
  // The old boundary at the even places, a midpoint of its edge between each two.
  REQUIRE(s.boundary.size() == 2 * m.boundary.size());
  for (std::size_t i = 0; i < m.boundary.size(); ++i) {
    REQUIRE(s.boundary[2 * i] == m.boundary[i]);
    const int a = m.boundary[i], b = m.boundary[(i + 1) % m.boundary.size()];
    const int mid = s.boundary[2 * i + 1];
    REQUIRE(mid >= m.source.rows());
    CHECK((s.source.row(mid) - 0.5 * (m.source.row(a) + m.source.row(b))).norm() == 0.0);
    CHECK((s.target.row(mid) - 0.5 * (m.target.row(a) + m.target.row(b))).norm() == 0.0);
  }
  // Each of the four children is similar to its parent, in both meshes.
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t) {
    for (int side = 0; side < 2; ++side) {
      const auto parent = sorted_angles(m, side, t);
      for (int child = 0; child < 4; ++child) {
        const auto a = sorted_angles(s, side, 4 * t + child);
        for (int k = 0; k < 3; ++k) REQUIRE(a[k] == Approx(parent[k]).margin(1e-9));
      }
    }
  }
}

TEST_CASE("subdivide_compatible_mesh: random and corpus meshes stay valid, angles unchanged") {
  for (const MeshCase& c : morphkit::test::random_meshes(25, 41)) require_subdivision(c);
  for (const MeshCase& c : morphkit::test::corpus_meshes()) require_subdivision(c);
  // Twice: the midpoints of the first subdivision are ordinary vertices of the second.
  const MeshCase c = morphkit::test::random_meshes(2, 7).back();
  require_subdivision({c.name + " subdivided", subdivide_compatible_mesh(c.mesh)});
}

TEST_CASE("subdivide_compatible_mesh: each triangle's layers go to its four children") {
  CompatibleMesh m = morphkit::test::random_meshes(1, 3).front().mesh;
  const Eigen::Index f = m.triangles.rows();
  m.layers.depth = Eigen::VectorXd::LinSpaced(f, 0.0, 1.0);
  m.layers.part = Eigen::VectorXi::LinSpaced(f, 0, static_cast<int>(f) - 1);
  for (Eigen::Index t = 0; t < f; ++t) m.layers.part_names.push_back("p" + std::to_string(t));
  const CompatibleMesh s = subdivide_compatible_mesh(m);
  REQUIRE(s.layers.depth.size() == 4 * f);
  REQUIRE(s.layers.part.size() == 4 * f);
  REQUIRE(s.layers.part_names == m.layers.part_names);
  for (Eigen::Index t = 0; t < 4 * f; ++t) {
    CHECK(s.layers.depth(t) == m.layers.depth(t / 4));
    CHECK(s.layers.part(t) == m.layers.part(t / 4));
  }
}

TEST_CASE("subdivide_compatible_mesh: bad input throws InvalidInput") {
  CompatibleMesh m = morphkit::test::random_meshes(1, 5).front().mesh;
  CompatibleMesh bad = m;
  bad.target.conservativeResize(bad.target.rows() - 1, 2);
  CHECK_THROWS_AS(subdivide_compatible_mesh(bad), morphkit::InvalidInput);
  bad = m;
  bad.triangles(0, 1) = static_cast<int>(m.source.rows());
  CHECK_THROWS_AS(subdivide_compatible_mesh(bad), morphkit::InvalidInput);
  bad = m;
  bad.boundary[0] = -1;
  CHECK_THROWS_AS(subdivide_compatible_mesh(bad), morphkit::InvalidInput);
  bad = m;
  std::swap(bad.boundary[0], bad.boundary[2]);  // a loop through pairs that no edge joins
  CHECK_THROWS_AS(subdivide_compatible_mesh(bad), morphkit::InvalidInput);
}

}  // namespace
