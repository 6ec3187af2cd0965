// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Valid compatible meshes for the refinement property tests: compatible_triangulation() of seeded
/// random polygon pairs (tests/support/test_polygons.h) and of the corpus pairs.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "core/refinement/refinement_mesh.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/check_helpers.h"
#include "core/triangulation/compatible_triangulation.h"
#include "core/triangulation/mesh_quality.h"
#include "support/test_polygons.h"

namespace morphkit::test {

struct MeshCase {
  std::string name;
  CompatibleMesh mesh;
};

/// `count` meshes of random pairs with 8 to 8 + 3 (count - 1) % 25 vertices, families mixed.
inline std::vector<MeshCase> random_meshes(int count, std::uint64_t seed = 1) {
  std::vector<MeshCase> out;
  for (int i = 0; i < count; ++i) {
    const int n = 8 + (3 * i) % 25;
    const std::uint64_t s = seed + 7919 * static_cast<std::uint64_t>(i);
    out.push_back({"random n=" + std::to_string(n) + " seed=" + std::to_string(s),
                   compatible_triangulation(random_polygon(n, s), random_polygon(n, s + 1))});
  }
  return out;
}

/// The pairs of testdata/polygons/corpus.txt, triangulated.
inline std::vector<MeshCase> corpus_meshes() {
  std::vector<MeshCase> out;
  for (const CorpusCase& c :
       read_corpus(std::string(MORPHKIT_TESTDATA_DIR) + "/polygons/corpus.txt")) {
    out.push_back({"corpus " + c.name, compatible_triangulation(c.source, c.target)});
  }
  return out;
}

/// 40 random meshes and the corpus meshes, the cases of the RefinementMesh operation tests.
inline std::vector<MeshCase> random_and_corpus_meshes() {
  std::vector<MeshCase> all = random_meshes(40);
  for (MeshCase& c : corpus_meshes()) all.push_back(std::move(c));
  return all;
}

/// The smaller of the two meshes' smallest angles, degrees.
inline double both_min(const RefinementMesh& m) { return std::min(m.min_angle(0), m.min_angle(1)); }

/// Requires check_compatible_mesh() of m to pass (naming the case and the problem if not).
inline void require_valid(const RefinementMesh& m, const std::string& name) {
  const auto validity = check_compatible_mesh(m.mesh());
  INFO(name << ": " << validity.problem);
  REQUIRE(validity.ok);
}

/// Six edge midpoints (boundary edges too), so that there are Steiner points to move, boundary
/// points to slide and valences that can be off.
inline void add_midpoints(RefinementMesh& m) {
  for (int step = 0; step < 6; ++step) {
    const auto tri = m.triangle((5 * step) % m.num_triangles());
    m.split_edge(tri[0], tri[1]);
  }
}

/// Smallest angle of one mesh side (0 source, 1 target) in degrees, through mesh_quality.h.
inline double min_angle_of(const CompatibleMesh& m, int side) {
  return angle_stats(side == 0 ? m.source : m.target, m.triangles).min_angle;
}

}  // namespace morphkit::test
