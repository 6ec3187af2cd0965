// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Visibility inside a simple polygon by walking its triangulation (internal to the triangulation
/// code). The dual graph of a polygon triangulation is a tree, so a walk from a source that narrows
/// an angular window edge by edge visits each triangle at most once: O(#visible triangles).
#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry/vec2.h"

namespace morphkit {

/// A bit set over candidate points.
using CandidateBits = std::vector<std::uint64_t>;

/// A simple polygon, its constrained Delaunay triangulation, and interior candidate points for
/// link-path bends: per triangle its centroid and three points pulled towards its corners, and the
/// midpoint of every interior edge (so that neighbouring triangles always see a common candidate).
class PolygonVisibility {
public:
  /// @param[in] polygon  counter-clockwise simple polygon, no repeated vertex.
  /// @throws InvalidInput if the polygon cannot be triangulated (not simple).
  explicit PolygonVisibility(std::vector<Vec2> polygon);

  /// Vertices w != v such that the open segment v-w lies strictly inside the polygon (polygon
  /// neighbours of v included when the triangulation has the edge), increasing index order.
  std::vector<int> visible_vertices(int v) const;

  const std::vector<Vec2>& candidates() const { return candidates_; }
  /// Candidates c such that the segment from vertex v to c lies strictly inside the polygon.
  CandidateBits candidates_visible_from_vertex(int v) const;
  /// Candidates visible from candidate c (c itself included).
  CandidateBits candidates_visible_from_candidate(int c) const;

private:
  template <class Visit>
  void walk(const Vec2& source, int tri, int entry_edge, Vec2 right, Vec2 left,
            Visit&& visit) const;
  template <class Visit>
  void walk_from_vertex(int v, Visit&& visit) const;
  template <class Visit>
  void walk_from_candidate(int c, Visit&& visit) const;

  std::vector<Vec2> pts_;
  std::vector<std::array<int, 3>> tris_;       // counter-clockwise
  std::vector<std::array<int, 3>> neighbour_;  // across edge k (opposite vertex k), -1 on boundary
  std::vector<std::vector<int>> vertex_tris_;  // triangles incident to each vertex
  std::vector<Vec2> candidates_;
  std::vector<std::array<int, 2>> candidate_tris_;  // triangle(s) holding each candidate (-1 none)
  std::vector<std::vector<int>> tri_candidates_;    // candidates inside or on each triangle
};

}  // namespace morphkit
