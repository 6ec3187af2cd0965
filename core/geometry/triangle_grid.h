// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/geometry/vec2.h"

namespace morphkit {

/// A uniform grid over the bounding box of a triangle mesh; each cell lists the triangles whose
/// bounding box touches it. For "is this point on the mesh" and "which triangles may touch this
/// box" queries. Cells are square, origin at the mesh's lower-left corner; a coordinate outside
/// the grid maps to the nearest border cell.
class TriangleGrid {
public:
  /// @param V  #V >= 1 by 2 vertices, finite; F  #F by 3 indices into V (either orientation).
  /// @param cell  wanted cell size in units of V; raised to at least 1/512 of the longer side of
  ///   the bounding box (so a few stray far vertices cannot blow up memory) and to 1e-9.
  /// @throws InvalidInput if V is empty or not finite, or an index is out of range.
  TriangleGrid(Points2 V, Triangles F, double cell);

  int col(double x) const;  ///< the column of abscissa x, clamped to 0 .. nx() - 1
  int row(double y) const;  ///< the row of ordinate y, clamped to 0 .. ny() - 1
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  /// The triangles (indices into F) whose bounding box touches cell (c, r), increasing.
  const std::vector<int>& cell(int c, int r) const { return cells_[index(c, r)]; }

  /// True if p is within tol (less than one cell) of a triangle (point_triangle_distance()).
  bool near_mesh(const Vec2& p, double tol) const;

private:
  std::size_t index(int c, int r) const { return static_cast<std::size_t>(r) * nx_ + c; }

  Points2 V_;
  Triangles F_;
  Vec2 origin_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
};

}  // namespace morphkit
