// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/geometry/vec2.h"

namespace morphkit {

/// A planar domain bounded by vertex loops (an outer loop and holes), with walls: segments that
/// paths routed through the domain may not touch (cuts already made). Used to route compatible
/// cuts (compatible_cuts()). Every test is exact (orient2d_sign()).
class LoopDomain {
public:
  /// @param V      #V by 2 loop vertices, no two equal.
  /// @param loops  index cycles into V, each with the domain on its left (the outer loop
  ///   counter-clockwise, holes clockwise); every vertex on exactly one loop.
  LoopDomain(const Points2& V, std::vector<std::vector<int>> loops);

  /// Is the segment from x to y inside the domain, touching no loop and no wall except at its
  /// ends? An end given as a loop vertex index (x_vertex, y_vertex >= 0) must be that vertex and
  /// the segment must leave it into the domain (strictly inside its interior angle); an end given
  /// as -1 must be a point strictly inside the domain and off every wall.
  bool clear(const Vec2& x, int x_vertex, const Vec2& y, int y_vertex) const;

  /// Adds the polyline from loop vertex a through `interior` (#m by 2) to loop vertex b as walls.
  void add_wall_path(int a, const Points2& interior, int b);

  /// All points: the loop vertices, then the interior points of the wall paths in order added.
  const Points2& points() const { return points_; }
  const std::vector<std::vector<int>>& loops() const { return loops_; }
  /// Wall segments as index pairs into points().
  const std::vector<std::array<int, 2>>& walls() const { return walls_; }
  Vec2 point(int i) const { return Vec2(points_(i, 0), points_(i, 1)); }

private:
  bool leaves_into_domain(int v, const Vec2& y) const;

  Points2 points_;
  int num_loop_vertices_ = 0;
  std::vector<std::vector<int>> loops_;
  std::vector<int> next_, prev_;  ///< along the loops, domain on the left
  std::vector<std::array<int, 2>> walls_;
};

}  // namespace morphkit
