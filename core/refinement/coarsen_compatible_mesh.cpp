// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/coarsen_compatible_mesh.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "core/refinement/refinement_smoother.h"

namespace morphkit {
namespace {

// A contraction may first leave the changed triangles down to this fraction of the floors.
constexpr double kSlack = 0.5;

}  // namespace

CoarseningResult coarsen_compatible_mesh(RefinementMesh& mesh, const std::array<double, 2>& floor,
                                         double max_edge) {
  CoarseningResult result;
  const int inputs = mesh.num_vertices() - mesh.num_steiner();
  for (bool removed = true; removed;) {
    removed = false;
    // Newest first: a removal moves the last vertex into the freed slot, which this sweep has
    // already visited (the next sweep sees it again).
    for (int v = mesh.num_vertices() - 1; v >= inputs; --v) {
      if (v >= mesh.num_vertices()) continue;
      std::vector<std::pair<double, int>> by_length;
      for (const int u : mesh.neighbours(v)) {
        const double l = (mesh.position(0, v) - mesh.position(0, u)).norm() *
                         (mesh.position(1, v) - mesh.position(1, u)).norm();
        by_length.emplace_back(l, u);
      }
      std::sort(by_length.begin(), by_length.end());
      for (const auto& [length, u] : by_length) {
        // The contraction may leave angles below the floor that flips and smoothing around it
        // then lift: it is tried on a copy, kept when the whole copy is at its floors.
        RefinementMesh trial = mesh;
        const int w =
            trial.try_collapse_keeping(v, u, {kSlack * floor[0], kSlack * floor[1]}, max_edge);
        if (w < 0) continue;
        int flips = 0, moves = 0;
        RefinementSmoother(trial).improve_around(w, &flips, &moves);
        if (!(trial.min_angle(0) >= floor[0] && trial.min_angle(1) >= floor[1])) continue;
        if (max_edge > 0.0 && trial.longest_edge() > max_edge) continue;  // flips, moves
        mesh = std::move(trial);
        ++result.collapses;
        result.flips += flips;
        result.moves += moves;
        removed = true;
        break;
      }
    }
  }
  return result;
}

}  // namespace morphkit
