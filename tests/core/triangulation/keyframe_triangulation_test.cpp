// SPDX-License-Identifier: GPL-3.0-or-later
// Property suite of keyframe_triangulation(): seeded random sequences of 3 to 5 polygons from
// different families must give one mesh valid in every shape, with the input rows kept; K = 2 is
// compatible_triangulation() unchanged; bad input is refused.
#include "core/triangulation/keyframe_triangulation.h"

#include <catch2/catch.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/triangulation/check_helpers.h"
#include "core/triangulation/check_keyframe_mesh.h"
#include "support/test_polygons.h"

namespace {

using morphkit::check_keyframe_mesh;
using morphkit::InvalidInput;
using morphkit::keyframe_triangulation;
using morphkit::KeyframeMesh;
using morphkit::KeyframeTriangulationStats;
using morphkit::Points2;

// Sequence i: 3 to 5 shapes of 8 to 40 vertices, consecutive shapes from different families.
std::vector<Points2> random_sequence(int i, std::string* label) {
  const int count = 3 + i % 3;
  const int n = 8 + (i * 13) % 33;
  std::ostringstream s;
  s << "sequence " << i << ": " << count << " shapes of " << n << " vertices";
  *label = s.str();
  std::vector<Points2> shapes;
  for (int k = 0; k < count; ++k) {
    // random_polygon() picks the family by seed % 3: consecutive shapes differ.
    const int family = (i + k) % 3;
    shapes.push_back(morphkit::test::random_polygon(
        n, static_cast<std::uint64_t>(3 * (100 * i + k + 1) + family)));
  }
  return shapes;
}

// "" when the mesh is valid and keeps every input row, else the problem.
std::string problem(const KeyframeMesh& mesh, const std::vector<Points2>& shapes) {
  const auto v = check_keyframe_mesh(mesh);
  if (!v.ok) return v.problem;
  if (mesh.shapes.size() != shapes.size()) return "wrong number of shapes";
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    if (mesh.shapes[k].topRows(shapes[k].rows()) != shapes[k]) {
      return "shape " + std::to_string(k) + " rows 0..N-1 differ from the input";
    }
  }
  return "";
}

}  // namespace

TEST_CASE("keyframe_triangulation: random sequences of 3 to 5 shapes are valid in all K",
          "[keyframe][property]") {
  std::vector<std::string> failures;
  int crossings = 0;
  const int count = 30;
  for (int i = 0; i < count; ++i) {
    std::string label;
    const std::vector<Points2> shapes = random_sequence(i, &label);
    try {
      KeyframeTriangulationStats stats;
      const KeyframeMesh mesh = keyframe_triangulation(shapes, {}, &stats);
      const std::string p = problem(mesh, shapes);
      if (!p.empty()) failures.push_back(label + ": " + p);
      CHECK(stats.pairs.size() == shapes.size() - 1);
      crossings += stats.overlay.crossings;
    } catch (const std::exception& e) {
      failures.push_back(label + ": threw " + e.what());
    }
  }
  INFO(failures.size() << " of " << count << " failed" << (failures.empty() ? "" : ": ")
                       << (failures.empty() ? "" : failures[0]));
  CHECK(failures.empty());
  CHECK(crossings > 0);  // the overlay really had crossing edges to split
}

TEST_CASE("keyframe_triangulation: a looped sequence A B C A and clockwise input", "[keyframe]") {
  const Points2 a = morphkit::test::random_star(20, 7);
  const Points2 b = morphkit::test::random_spiky(20, 8);
  const Points2 c = morphkit::test::random_spiral_or_comb(20, 9);
  const std::vector<Points2> loop = {a, b, c, a};
  const KeyframeMesh mesh = keyframe_triangulation(loop);
  CHECK(problem(mesh, loop).empty());
  const std::vector<Points2> cw = {morphkit::test::reversed(a), morphkit::test::reversed(b),
                                   morphkit::test::reversed(c)};
  CHECK(problem(keyframe_triangulation(cw), cw).empty());
}

TEST_CASE("keyframe_triangulation: K = 2 is compatible_triangulation()", "[keyframe]") {
  const Points2 a = morphkit::test::random_star(30, 3);
  const Points2 b = morphkit::test::random_spiky(30, 4);
  const morphkit::CompatibleMesh pair = morphkit::compatible_triangulation(a, b);
  const KeyframeMesh mesh = keyframe_triangulation({a, b});
  REQUIRE(mesh.shapes.size() == 2);
  CHECK(mesh.shapes[0] == pair.source);
  CHECK(mesh.shapes[1] == pair.target);
  CHECK(mesh.triangles == pair.triangles);
  CHECK(mesh.boundary == pair.boundary);
}

TEST_CASE("keyframe_triangulation: deterministic, and identical shapes add no crossing",
          "[keyframe]") {
  const Points2 a = morphkit::test::random_star(16, 11);
  const Points2 b = morphkit::test::random_spiky(16, 12);
  const KeyframeMesh m1 = keyframe_triangulation({a, b, b});
  const KeyframeMesh m2 = keyframe_triangulation({a, b, b});
  CHECK(m1.triangles == m2.triangles);
  CHECK(m1.shapes[2] == m2.shapes[2]);
  KeyframeTriangulationStats stats;
  const KeyframeMesh same = keyframe_triangulation({a, b, b}, {}, &stats);
  CHECK(stats.overlay.crossings == 0);  // both pairwise meshes are the same triangulation
  CHECK(same.shapes[1] == same.shapes[2]);
}

TEST_CASE("keyframe_triangulation: bad input", "[keyframe]") {
  const Points2 a = morphkit::test::random_star(10, 1);
  CHECK_THROWS_AS(keyframe_triangulation({a}), InvalidInput);
  CHECK_THROWS_WITH(keyframe_triangulation({a, a, morphkit::test::random_star(11, 2)}),
                    Catch::Contains("shape 2 has 11 vertices, shape 0 has 10"));
  CHECK_THROWS_WITH(keyframe_triangulation({a, a, morphkit::test::reversed(a)}),
                    Catch::Contains("shape 2: "));
}
