// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/keyframe_triangulation.h"

#include <string>

#include "core/errors.h"
#include "core/triangulation/check_keyframe_mesh.h"
#include "core/triangulation/remove_steiner_vertices.h"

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
  // Each shape in turn is the hub of the pairwise meshes until the overlay is valid (rounding
  // can leave a sliver inverted for one hub and not for another).
  std::string problem;
  for (int hub = 0; hub < count; ++hub) {
    KeyframeTriangulationStats local;
    std::vector<CompatibleMesh> pairs;
    for (int k = 0; k < count; ++k) {
      if (k == hub) continue;
      CompatibleTriangulationOptions o = options;
      if (options.progress && hub == 0) {
        const double share = 1.0 / (count - 1), done = share * static_cast<double>(pairs.size());
        o.progress = [&options, share, done](double f) { options.progress(done + share * f); };
      } else {
        o.progress = nullptr;  // a retry reports nothing: the fraction already reached 1
      }
      CompatibleTriangulationStats pair_stats;
      try {
        pairs.push_back(compatible_triangulation(shapes[hub], shapes[k], o, &pair_stats));
      } catch (const InvalidInput& e) {
        if (count == 2) throw;
        throw InvalidInput("shape " + std::to_string(k) + ": " + e.what());
      }
      local.pairs.push_back(pair_stats);
    }
    if (count == 2) {
      if (stats) *stats = local;
      return KeyframeMesh::from_pair(pairs[0]);
    }
    KeyframeMesh mesh = keyframe_overlay(pairs, &local.overlay);
    // Back to input order: the hub's shape is shapes[0] of the overlay.
    std::vector<Points2> ordered(static_cast<std::size_t>(count));
    for (int k = 0, j = 1; k < count; ++k) {
      ordered[static_cast<std::size_t>(k)] = std::move(mesh.shapes[k == hub ? 0 : j++]);
    }
    mesh.shapes = std::move(ordered);
    const MeshValidity validity = check_keyframe_mesh(mesh);
    if (validity.ok) {
      local.hub = hub;
      KeyframeMesh cleaned = remove_steiner_vertices(mesh, &local.removed_steiner);
      if (!check_keyframe_mesh(cleaned).ok) {  // never expected: keep the valid overlay
        cleaned = std::move(mesh);
        local.removed_steiner = 0;
      }
      if (stats) *stats = local;
      return cleaned;
    }
    if (hub == 0) problem = validity.problem;
  }
  throw SolverError(
      "keyframe triangulation: the overlaid mesh is invalid for every choice of "
      "hub shape; with shape 0: " +
      problem);
}

}  // namespace morphkit
