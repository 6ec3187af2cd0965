// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The only door to CGAL: constrained Delaunay triangulation of a simple polygon, and of a domain
/// bounded by several loops with extra constraint segments.
#include <array>
#include <vector>

#include "core/geometry/polygon.h"

namespace morphkit {

/// Constrained Delaunay triangulation (CGAL, exact predicates) of the inside of a simple polygon.
/// @param[in] V  #V by 2 vertices of a simple polygon, counter-clockwise, no repeated vertex.
/// @return #F by 3 counter-clockwise triangles over the rows of V, covering the polygon, no new
/// vertex.
/// @throws InvalidInput if the boundary constraints intersect (the polygon is not simple).
Triangles cdt_polygon(const Points2& V);

/// Constrained Delaunay triangulation (CGAL, exact predicates) of a domain bounded by loops, with
/// extra constraint segments inside it (edges of every output triangle never cross them).
/// @param[in] V         #V by 2 points, no two equal.
/// @param[in] loops     closed vertex cycles (indices into V) bounding the domain: a point is
/// inside
///   when it is enclosed by an odd number of loops (the outer loop and its holes).
/// @param[in] segments  further constraint edges (index pairs), which do not bound the domain.
/// @return counter-clockwise triangles over the rows of V covering the domain, no new vertex;
///   every loop edge and segment is an edge of the triangulation.
/// @throws InvalidInput if two constraints cross (a constraint through a point is split there;
///   callers that need it must not pass one).
Triangles cdt_domain(const Points2& V, const std::vector<std::vector<int>>& loops,
                     const std::vector<std::array<int, 2>>& segments);

}  // namespace morphkit
