// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The only door to CGAL: constrained Delaunay triangulation of a simple polygon.
#include "core/geometry/polygon.h"

namespace morphkit {

/// Constrained Delaunay triangulation (CGAL, exact predicates) of the inside of a simple polygon.
/// @param[in] V  #V by 2 vertices of a simple polygon, counter-clockwise, no repeated vertex.
/// @return #F by 3 counter-clockwise triangles over the rows of V, covering the polygon, no new
/// vertex.
/// @throws InvalidInput if the boundary constraints intersect (the polygon is not simple).
Triangles cdt_polygon(const Points2& V);

}  // namespace morphkit
