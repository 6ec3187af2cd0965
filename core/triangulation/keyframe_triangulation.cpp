// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/keyframe_triangulation.h"

#include <string>

#include "core/errors.h"
#include "core/triangulation/check_keyframe_mesh.h"

namespace morphkit {

KeyframeMesh keyframe_triangulation(const std::vector<Points2>& shapes,
                                    const CompatibleTriangulationOptions& options,
                                    KeyframeTriangulationStats* stats) {
  const int count = static_cast<int>(shapes.size());
  if (count < 2) {
    throw InvalidInput("a keyframe sequence needs at least 2 shapes, got " + std::to_string(count));
  }
  for (int k = 1; k < count; ++k) {
    if (shapes[k].rows() != shapes[0].rows()) {
      throw InvalidInput("shape " + std::to_string(k) + " has " + std::to_string(shapes[k].rows()) +
                         " vertices, shape 0 has " + std::to_string(shapes[0].rows()));
    }
  }
  KeyframeTriangulationStats local;
  std::vector<CompatibleMesh> pairs;
  for (int k = 1; k < count; ++k) {
    CompatibleTriangulationOptions o = options;
    if (options.progress) {
      const double share = 1.0 / (count - 1), done = share * (k - 1);
      o.progress = [&options, share, done](double f) { options.progress(done + share * f); };
    }
    CompatibleTriangulationStats pair_stats;
    try {
      pairs.push_back(compatible_triangulation(shapes[0], shapes[k], o, &pair_stats));
    } catch (const InvalidInput& e) {
      if (count == 2) throw;
      throw InvalidInput("shape " + std::to_string(k) + ": " + e.what());
    }
    local.pairs.push_back(pair_stats);
  }
  if (stats) *stats = local;
  if (count == 2) return KeyframeMesh::from_pair(pairs[0]);

  KeyframeMesh mesh = keyframe_overlay(pairs, stats ? &stats->overlay : nullptr);
  const MeshValidity validity = check_keyframe_mesh(mesh);
  if (!validity.ok) {
    throw SolverError("keyframe triangulation: the overlaid mesh is invalid: " + validity.problem);
  }
  return mesh;
}

}  // namespace morphkit
