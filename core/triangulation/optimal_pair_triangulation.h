// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/triangulation/polygon_visibility.h"

namespace morphkit {

/// Steiner-free compatible triangulations of two corresponding polygons and of every sub-polygon
/// cut off by a chord, maximising the smallest angle over both meshes. Dynamic programming over the
/// chords that are diagonals of both polygons (every compatible triangulation without Steiner
/// points uses only those): O(n^3) time, O(n^2) memory.
class SteinerFreeTable {
public:
  /// @param[in] p, q    #n counter-clockwise polygons, vertex i corresponds to vertex i
  /// @param[in] vp, vq  their visibility structures
  SteinerFreeTable(const std::vector<Vec2>& p, const std::vector<Vec2>& q,
                   const PolygonVisibility& vp, const PolygonVisibility& vq);
  /// The same from sight lines already known: seen_p[i] lists the vertices that vertex i of p sees
  /// (PolygonVisibility::visible_vertices), seen_q likewise.
  SteinerFreeTable(const std::vector<Vec2>& p, const std::vector<Vec2>& q,
                   const std::vector<std::vector<int>>& seen_p,
                   const std::vector<std::vector<int>>& seen_q);

  /// Best smallest angle (radians) over Steiner-free compatible triangulations of the sub-polygon
  /// i, i+1, ..., j (indices mod n) closed by the chord j-i; 0 when there is none.
  double value(int i, int j) const { return best_[i * n_ + length(i, j)]; }
  bool solvable(int i, int j) const { return value(i, j) > 0; }
  /// That triangulation (counter-clockwise triangles over 0..n-1). @pre solvable(i, j)
  std::vector<std::array<int, 3>> triangles(int i, int j) const;
  int size() const { return n_; }

private:
  int length(int i, int j) const { return (j - i + n_) % n_; }
  int n_;
  std::vector<double> best_;  // best_[i * n + L]: interval from i of L edges
  std::vector<int> pick_;     // apex of the triangle on the closing chord
};

/// The whole pair's best Steiner-free compatible triangulation, or nothing if none exists.
std::optional<std::vector<std::array<int, 3>>> optimal_pair_triangulation(
    const std::vector<Vec2>& p, const std::vector<Vec2>& q, const PolygonVisibility& vp,
    const PolygonVisibility& vq);

}  // namespace morphkit
