// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Valid compatible meshes for the refinement property tests: compatible_triangulation() of seeded
/// random polygon pairs (tests/support/test_polygons.h) and of the corpus pairs.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "core/triangulation/compatible_triangulation.h"
#include "core/triangulation/check_helpers.h"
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

/// Smallest angle of one mesh side (0 source, 1 target) in degrees, through mesh_quality.h.
inline double min_angle_of(const CompatibleMesh& m, int side) {
  return angle_stats(side == 0 ? m.source : m.target, m.triangles).min_angle;
}

}  // namespace morphkit::test
