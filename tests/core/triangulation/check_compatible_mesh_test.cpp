// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/check_compatible_mesh.h"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "core/triangulation/check_helpers.h"

namespace {

using morphkit::check_compatible_mesh;
using morphkit::CompatibleMesh;
using morphkit::Points2;
using morphkit::Triangles;
using morphkit::test::polygon;

Triangles tris(std::initializer_list<std::array<int, 3>> rows) {
  Triangles F(static_cast<Eigen::Index>(rows.size()), 3);
  Eigen::Index f = 0;
  for (const auto& r : rows) {
    F.row(f++) << r[0], r[1], r[2];
  }
  return F;
}

// Square -> quadrilateral with one interior Steiner point (a fan of 4 triangles).
CompatibleMesh fan_mesh() {
  CompatibleMesh m;
  m.source = polygon({0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5});
  m.target = polygon({0, 0, 2, 0, 2, 1, 0, 2, 0.8, 0.8});
  m.triangles = tris({{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}});
  m.boundary = {0, 1, 2, 3};
  m.num_input_vertices = 4;
  return m;
}

// Square with a boundary Steiner point (4, on edge 1-2) and an interior one (5).
CompatibleMesh boundary_steiner_mesh() {
  CompatibleMesh m;
  m.source = polygon({0, 0, 2, 0, 2, 2, 0, 2, 2, 1, 1, 1});
  m.target = polygon({0, 0, 3, 0, 3, 2, 0, 3, 3.2, 1, 1.2, 1.3});
  m.triangles = tris({{0, 1, 5}, {1, 4, 5}, {4, 2, 5}, {2, 3, 5}, {3, 0, 5}});
  m.boundary = {0, 1, 4, 2, 3};
  m.num_input_vertices = 4;
  return m;
}

// Square with an inner triangle 4-5-6 (triangle 7), ring triangulated around it.
CompatibleMesh ring_mesh() {
  CompatibleMesh m;
  m.source = polygon({0, 0, 3, 0, 3, 3, 0, 3, 1, 1, 2, 1, 1.5, 2});
  m.target = m.source * 2.0;
  m.target(6, 0) += 0.3;
  m.triangles = tris(
      {{0, 1, 5}, {0, 5, 4}, {1, 2, 5}, {2, 6, 5}, {2, 3, 6}, {3, 4, 6}, {3, 0, 4}, {4, 5, 6}});
  m.boundary = {0, 1, 2, 3};
  m.num_input_vertices = 4;
  return m;
}

std::string problem(const CompatibleMesh& m) {
  const auto v = check_compatible_mesh(m);
  CHECK(v.ok == v.problem.empty());
  return v.problem;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("check_compatible_mesh: hand-built valid meshes pass") {
  CHECK(problem(fan_mesh()) == "");
  CHECK(problem(boundary_steiner_mesh()) == "");
  CHECK(problem(ring_mesh()) == "");
  // Any cyclic start of the boundary is accepted.
  CompatibleMesh m = boundary_steiner_mesh();
  m.boundary = {2, 3, 0, 1, 4};
  CHECK(problem(m) == "");
  // No Steiner points at all: a triangle.
  CompatibleMesh t;
  t.source = polygon({0, 0, 1, 0, 0, 1});
  t.target = polygon({0, 0, 5, 1, -1, 2});
  t.triangles = tris({{0, 1, 2}});
  t.boundary = {0, 1, 2};
  t.num_input_vertices = 3;
  CHECK(problem(t) == "");
}

TEST_CASE("check_compatible_mesh: clockwise input keeps input order in mesh.boundary") {
  // Input polygons are clockwise: 0 (0,0), 1 (0,1), 2 (1,1), 3 (1,0). Triangles stay
  // counter-clockwise, so their boundary loop runs 0-3-2-1; mesh.boundary lists input order.
  CompatibleMesh m;
  m.source = polygon({0, 0, 0, 1, 1, 1, 1, 0});
  m.target = polygon({0, 0, 0, 2, 1, 1.5, 1, 0});
  m.triangles = tris({{0, 3, 2}, {0, 2, 1}});
  m.boundary = {0, 1, 2, 3};
  m.num_input_vertices = 4;
  CHECK(problem(m) == "");
  m.boundary = {0, 3, 2, 1};  // the loop itself lists the input vertices in decreasing order
  CHECK(contains(problem(m), "decreasing order"));
}

TEST_CASE("check_compatible_mesh: a triangle flipped in the target only") {
  CompatibleMesh m = fan_mesh();
  m.target.row(4) << 2.5, 0.5;  // Steiner point pushed outside the target quadrilateral
  CHECK(problem(m) == "triangle 1 has non-positive signed area in target (2A = -0.5)");
  CompatibleMesh z = fan_mesh();
  z.target.row(4) << 1.0, 0.0;  // on the line through vertices 0 and 1: zero area
  CHECK(contains(problem(z), "triangle 0 has non-positive signed area in target"));
}

TEST_CASE("check_compatible_mesh: a missing triangle leaves a hole") {
  CompatibleMesh m = ring_mesh();
  m.triangles.conservativeResize(7, 3);  // drop the inner triangle 4-5-6
  CHECK(contains(problem(m), "boundary has more than one loop"));
}

TEST_CASE("check_compatible_mesh: a duplicated triangle") {
  CompatibleMesh m = fan_mesh();
  m.triangles.conservativeResize(5, 3);
  m.triangles.row(4) = m.triangles.row(1);
  const std::string p = problem(m);
  CHECK((contains(p, "same direction") || contains(p, "shared by 3 triangles")));
}

TEST_CASE("check_compatible_mesh: a wrong boundary") {
  CompatibleMesh m = fan_mesh();
  m.boundary = {0, 2, 1, 3};
  CHECK(contains(problem(m), "is not the boundary loop of the triangles"));
  m.boundary = {0, 1, 2};
  CHECK(contains(problem(m), "is not the boundary loop of the triangles"));
  m.boundary = {0, 1, 2, 3, 4};
  CHECK(contains(problem(m), "is not the boundary loop of the triangles"));
}

TEST_CASE("check_compatible_mesh: input vertices out of order on the boundary") {
  CompatibleMesh m = boundary_steiner_mesh();
  m.num_input_vertices = 5;  // claims vertex 4 is an input vertex: it sits between 1 and 2
  CHECK(problem(m) ==
        "input vertex 4 found on the boundary where input vertex 2 was expected (input vertices "
        "must be in order)");
  CompatibleMesh r = ring_mesh();
  r.num_input_vertices = 5;  // vertex 4 is interior
  CHECK(problem(r) == "input vertex 4 is not on the boundary");
}

TEST_CASE("check_compatible_mesh: index out of range") {
  CompatibleMesh m = fan_mesh();
  m.triangles(1, 2) = 99;
  CHECK(problem(m) == "triangle 1 has vertex index 99 out of range [0, 5)");
  m.triangles(1, 2) = -1;
  CHECK(problem(m) == "triangle 1 has vertex index -1 out of range [0, 5)");
  m.triangles(1, 2) = 1;
  CHECK(contains(problem(m), "triangle 1 repeats a vertex"));
}

TEST_CASE("check_compatible_mesh: a non-manifold edge") {
  CompatibleMesh m = fan_mesh();
  // Vertex 5 outside the square and a third triangle on the interior edge 0-4.
  m.source.conservativeResize(6, 2);
  m.target.conservativeResize(6, 2);
  m.source.row(5) << -0.5, 0.6;
  m.target.row(5) << -0.5, 0.9;
  m.triangles.conservativeResize(5, 3);
  m.triangles.row(4) << 0, 4, 5;
  CHECK(problem(m) == "edge 0-4 is shared by 3 triangles (non-manifold)");
}

TEST_CASE("check_compatible_mesh: an extra unused vertex") {
  CompatibleMesh m = fan_mesh();
  m.source.conservativeResize(6, 2);
  m.target.conservativeResize(6, 2);
  m.source.row(5) << 0.2, 0.7;
  m.target.row(5) << 0.2, 0.7;
  CHECK(problem(m) == "vertex 5 is not used by any triangle");
}

TEST_CASE("check_compatible_mesh: mismatched sizes and non-finite coordinates") {
  CompatibleMesh m = fan_mesh();
  m.target.conservativeResize(4, 2);
  CHECK(problem(m) == "source has 5 vertices but target has 4");
  CompatibleMesh n = fan_mesh();
  n.target(4, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(problem(n) == "target vertex 4 has a non-finite coordinate");
  CompatibleMesh k = fan_mesh();
  k.num_input_vertices = 6;
  CHECK(contains(problem(k), "num_input_vertices is 6"));
  CompatibleMesh e = fan_mesh();
  e.triangles.resize(0, 3);
  CHECK(problem(e) == "mesh has no triangles");
}

TEST_CASE("check_compatible_mesh: positive triangles whose boundary wraps twice") {
  // A fan around vertex 5 whose rim visits angles 0, 144, 288, 432 and 576 degrees in the target:
  // every triangle is positive, the topology is a disk, but the boundary is a pentagram.
  CompatibleMesh m;
  m.source.resize(6, 2);
  m.target.resize(6, 2);
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < 5; ++i) {
    m.source.row(i) << std::cos(2 * pi * i / 5), std::sin(2 * pi * i / 5);
    m.target.row(i) << std::cos(4 * pi * i / 5), std::sin(4 * pi * i / 5);
  }
  m.source.row(5) << 0, 0;
  m.target.row(5) << 0, 0;
  m.triangles = tris({{0, 1, 5}, {1, 2, 5}, {2, 3, 5}, {3, 4, 5}, {4, 0, 5}});
  m.boundary = {0, 1, 2, 3, 4};
  m.num_input_vertices = 5;
  const std::string p = problem(m);
  CHECK(contains(p, "target boundary: edges "));
  CHECK(contains(p, "intersect"));
}

namespace {

// Square [0, 3]^2 (vertices 0..3) around the hole [1, 2]^2 (4..7, both counter-clockwise in input
// order): 8 triangles, two per side.
CompatibleMesh annulus_mesh() {
  CompatibleMesh m;
  m.source = polygon({0, 0, 3, 0, 3, 3, 0, 3, 1, 1, 2, 1, 2, 2, 1, 2});
  m.target = m.source;
  m.target.col(0) *= 2.0;
  m.triangles.resize(8, 3);
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    m.triangles.row(2 * i) << i, j, 4 + j;
    m.triangles.row(2 * i + 1) << i, 4 + j, 4 + i;
  }
  m.boundary = {0, 1, 2, 3};
  m.holes = {{4, 5, 6, 7}};
  m.num_input_vertices = 8;
  return m;
}

}  // namespace

TEST_CASE("check_compatible_mesh: a mesh with a hole is valid when the hole is listed") {
  CompatibleMesh m = annulus_mesh();
  const auto v = check_compatible_mesh(m);
  INFO(v.problem);
  CHECK(v.ok);
  m.holes[0] = {7, 6, 5, 4};  // the other direction is the same loop: the input order is checked
  CHECK(contains(check_compatible_mesh(m).problem,
                 "mesh.holes[0] lists the input vertices in "
                 "decreasing order"));
  m.holes[0] = {5, 6, 7, 4};  // another start
  CHECK(check_compatible_mesh(m).ok);
}

TEST_CASE("check_compatible_mesh: holes missing, extra, or out of order are refused") {
  CompatibleMesh m = annulus_mesh();
  m.holes.clear();
  CHECK(contains(check_compatible_mesh(m).problem, "boundary has more than one loop"));
  m = annulus_mesh();
  m.holes.push_back({4, 5, 6});
  CHECK(contains(check_compatible_mesh(m).problem,
                 "the triangles have 2 boundary loops, but the mesh lists 3"));
  m = annulus_mesh();
  m.holes[0] = {4, 5, 6};
  CHECK(contains(check_compatible_mesh(m).problem,
                 "mesh.holes[0] (3 vertices) is not a boundary loop"));
  // Input numbering: the hole must hold the indices after the outer loop's, in order.
  m = annulus_mesh();
  m.num_input_vertices = 6;  // 6, 7 become Steiner points: fine, they are on the hole
  CHECK(check_compatible_mesh(m).ok);
  m = annulus_mesh();
  std::swap(m.boundary, m.holes[0]);  // the outer loop listed as the hole
  CHECK(contains(check_compatible_mesh(m).problem, "input vertex 0 is not on the boundary"));
}

namespace {

// Two fan squares side by side (shifted by dx in x): part 0 is fan_mesh(), part 1 its copy with
// the input vertices numbered after part 0's, its Steiner point last.
CompatibleMesh two_part_mesh(double dx) {
  const CompatibleMesh a = fan_mesh();
  CompatibleMesh m;
  m.source.resize(10, 2);
  m.target.resize(10, 2);
  const int id[5] = {4, 5, 6, 7, 9};  // part 1's vertices 0..4
  m.source.topRows(4) = a.source.topRows(4);
  m.target.topRows(4) = a.target.topRows(4);
  m.source.row(8) = a.source.row(4);
  m.target.row(8) = a.target.row(4);
  for (int v = 0; v < 5; ++v) {
    m.source.row(id[v]) = a.source.row(v) + Eigen::RowVector2d(dx, 0);
    m.target.row(id[v]) = a.target.row(v) + Eigen::RowVector2d(dx, 0);
  }
  m.triangles = tris(
      {{0, 1, 8}, {1, 2, 8}, {2, 3, 8}, {3, 0, 8}, {4, 5, 9}, {5, 6, 9}, {6, 7, 9}, {7, 4, 9}});
  m.boundary = {0, 1, 2, 3};
  m.holes = {{4, 5, 6, 7}};
  m.num_input_vertices = 8;
  return m;
}

TEST_CASE("check_compatible_mesh: two parts side by side are valid, Euler characteristic 2") {
  const auto v = check_compatible_mesh(two_part_mesh(3.0));
  INFO(v.problem);
  CHECK(v.ok);
}

TEST_CASE("check_compatible_mesh: overlapping parts are refused") {
  const auto v = check_compatible_mesh(two_part_mesh(0.5));
  CHECK_FALSE(v.ok);
  CHECK_THAT(v.problem, Catch::Contains("source: parts 0 and 1 touch at (1, 0)"));
  CompatibleMesh inside = two_part_mesh(0.0);  // part 1 shrunk into part 0's interior
  for (Points2* V : {&inside.source, &inside.target}) {
    for (const int v : {4, 5, 6, 7, 9}) V->row(v) = 0.5 * V->row(v) + Eigen::RowVector2d(0.2, 0.2);
  }
  const auto w = check_compatible_mesh(inside);
  CHECK_FALSE(w.ok);
  CHECK_THAT(w.problem, Catch::Contains("part 1 overlaps part 0"));
}

TEST_CASE("check_compatible_mesh: a part listed without its own loop count is refused") {
  CompatibleMesh m = two_part_mesh(3.0);
  m.holes.clear();
  const auto v = check_compatible_mesh(m);
  CHECK_FALSE(v.ok);
  CHECK_THAT(v.problem, Catch::Contains("more than one loop"));
}

}  // namespace
