// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/coarsen_compatible_mesh.h"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include "core/refinement/refinement_smoother.h"

namespace morphkit {
namespace {

// A contraction may first leave the changed triangles down to this fraction of the floors.
constexpr double kSlack = 0.5;
// A removal may change what removals within this many rings of the kept vertex can do.
constexpr int kRings = 4;
// The vertices within this many rings of the kept vertex move together to lift the angles a
// removal left below a floor ...
constexpr int kPolishRings = 3;
// ... aiming this far above the floor (degrees), so that they do not stop just short of it.
constexpr double kPolishMargin = 0.05;

// Vertex w and the vertices within `rings` rings of it, ascending.
std::vector<int> rings_around(const RefinementMesh& mesh, int w, int rings) {
  std::vector<int> near = mesh.neighbours(w);
  near.push_back(w);
  for (int ring = 1; ring < rings; ++ring) {
    for (const int x : std::vector<int>(near))
      for (const int y : mesh.neighbours(x)) near.push_back(y);
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
  }
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  return near;
}

// Per mesh, the smallest angle of the triangles of `after` that differ from those of `before`
// at the same index (other vertices, or a vertex moved; 180 when none does). The others keep
// the angles they had, so this is all a trial made from a copy of `before` needs checking.
std::array<double, 2> changed_min_angles(const RefinementMesh& before,
                                         const RefinementMesh& after) {
  std::array<double, 2> lowest{180.0, 180.0};
  for (int t = 0; t < after.num_triangles(); ++t) {
    const auto& tri = after.triangle(t);
    bool same = t < before.num_triangles() && before.triangle(t) == tri;
    for (int k = 0; k < 3 && same; ++k)
      same = tri[k] < before.num_vertices() &&
             before.position(0, tri[k]) == after.position(0, tri[k]) &&
             before.position(1, tri[k]) == after.position(1, tri[k]);
    if (same) continue;
    for (int side = 0; side < 2; ++side)
      lowest[side] = std::min(lowest[side], after.triangle_min_angle(side, t));
  }
  return lowest;
}

bool keeps(const std::array<double, 2>& angles, const std::array<double, 2>& floor) {
  return angles[0] >= floor[0] && angles[1] >= floor[1];
}

// Lifts the angles around w of each mesh of `trial` whose changed triangles' smallest angle
// (`lowest`, per mesh) is below its floor by a joint move of the vertices near w
// (RefinementSmoother::polish_interior() on that region; a move in one mesh leaves the other's
// angles as they are).
void polish_near(RefinementMesh& trial, int w, const std::array<double, 2>& lowest,
                 const std::array<double, 2>& floor) {
  const std::vector<int> region = rings_around(trial, w, kPolishRings);
  RefinementSmoother smoother(trial);
  for (int side = 0; side < 2; ++side)
    if (lowest[side] < floor[side])
      smoother.polish_interior(side, std::min(floor[side] + kPolishMargin, 59.99), &region);
}

}  // namespace

CoarseningResult coarsen_compatible_mesh(RefinementMesh& mesh, const std::array<double, 2>& floor,
                                         double max_edge) {
  CoarseningResult result;
  const int inputs = mesh.num_vertices() - mesh.num_steiner();
  // A vertex is tried again only once a removal has changed the mesh near it.
  std::vector<char> pending(mesh.num_vertices(), 1);
  // A flip never lowers the smaller minimum of the two meshes' angles around it, smoothing never
  // lowers a mesh's own: with one floor for both (and no edge bound, which smoothing could
  // break) improving around a removal keeps the floors.
  const bool in_place = floor[0] == floor[1] && !(max_edge > 0.0);
  for (bool removed = true; removed;) {
    removed = false;
    // Newest first: a removal moves the last vertex into the freed slot, which this sweep has
    // already visited (the next sweep sees it again).
    for (int v = mesh.num_vertices() - 1; v >= inputs; --v) {
      if (v >= mesh.num_vertices() || !pending[v]) continue;
      pending[v] = 0;
      std::vector<std::pair<double, int>> by_length;
      for (const int u : mesh.neighbours(v)) {
        const double l = (mesh.position(0, v) - mesh.position(0, u)).norm() *
                         (mesh.position(1, v) - mesh.position(1, u)).norm();
        by_length.emplace_back(l, u);
      }
      std::sort(by_length.begin(), by_length.end());
      for (const auto& [length, u] : by_length) {
        const int last = mesh.num_vertices() - 1;
        int w = -1, flips = 0, moves = 0;
        if (in_place) w = mesh.try_collapse_keeping(v, u, floor, max_edge);
        if (w >= 0) {
          // The contraction alone keeps the floors (every other triangle is as it was), and
          // with equal floors neither flips nor smoothing can take a mesh below its floor: no
          // copy needed.
          RefinementSmoother(mesh).improve_around(w, &flips, &moves);
        } else {
          // The contraction may leave angles below the floor that flips and smoothing around
          // it then lift: it is tried on a copy, kept when the whole copy is at its floors.
          RefinementMesh trial = mesh;
          w = trial.try_collapse_keeping(v, u, {kSlack * floor[0], kSlack * floor[1]}, max_edge);
          if (w < 0) continue;
          RefinementSmoother(trial).improve_around(w, &flips, &moves);
          std::array<double, 2> lowest = changed_min_angles(mesh, trial);
          if (!keeps(lowest, floor)) {
            polish_near(trial, w, lowest, floor);
            lowest = changed_min_angles(mesh, trial);
          }
          if (!keeps(lowest, floor)) continue;
          if (max_edge > 0.0 && trial.longest_edge() > max_edge) continue;  // flips, moves
          mesh = std::move(trial);
        }
        result.flips += flips;
        result.moves += moves;
        ++result.collapses;
        removed = true;
        pending[v] = pending[last];  // the last vertex took slot v
        pending.pop_back();
        for (const int x : rings_around(mesh, w, kRings + 1)) pending[x] = 1;
        break;
      }
    }
  }
  return result;
}

}  // namespace morphkit
