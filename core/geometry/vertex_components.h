// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/geometry/polygon.h"

namespace morphkit {

/// Connected components of a triangle mesh: two vertices are connected when a chain of triangles
/// sharing vertices joins them. Components are numbered 0, 1, ... in the order of their smallest
/// vertex (vertex 0's component is 0); a vertex used by no triangle is a component of its own.
/// @param F   #F by 3 vertex indices, each in [0, nv).
/// @param nv  number of vertices.
/// @param count  when not null, receives the number of components.
/// @return #nv component ids. @throws InvalidInput for an index out of range.
std::vector<int> vertex_components(const Triangles& F, int nv, int* count = nullptr);

}  // namespace morphkit
