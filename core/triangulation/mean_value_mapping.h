// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <vector>

#include "core/geometry/vec2.h"

namespace morphkit {

/// Places the interior vertices of a triangulation in a second domain (thesis 3.3.2, eqs. 3.3-3.6):
/// each interior vertex keeps its Floater mean value coordinates with respect to its neighbours in
/// the first domain, giving the sparse system (I - Lambda_II) x_I = Lambda_IB x_B, solved with LU.
/// With a convex target boundary and no interior edge joining two vertices of one straight side,
/// the result is a valid (fold-free) triangulation (Floater 2003).
/// @param[in] tris          counter-clockwise triangles over vertex indices
/// @param[in] from          positions of all vertices in the first domain (valid triangulation)
/// @param[in] is_interior   which vertices are interior (unknown in the second domain)
/// @param[in,out] to        positions in the second domain; boundary entries are read, interior
///                          entries are written
/// @throws SolverError if the linear system cannot be factorised.
void map_interior_vertices(const std::vector<std::array<int, 3>>& tris,
                           const std::vector<Vec2>& from, const std::vector<bool>& is_interior,
                           std::vector<Vec2>& to);

}  // namespace morphkit
