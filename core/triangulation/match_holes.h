// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/geometry/polygon_with_holes.h"

namespace morphkit {

/// Which hole of Q corresponds to each hole of P, by position and size. Each hole is described in
/// its shape's own frame: its area centroid minus the outer loop's area centroid, divided by
/// r = sqrt(|outer area|), and its size sqrt(|hole area|) / r. The cost of matching hole i of P
/// with hole j of Q is the squared distance of the centroids plus the squared difference of the
/// sizes; the matching minimises the summed cost, exhaustively over all permutations for up to 8
/// holes (ties: the permutation first in lexicographic order), greedily above (cheapest remaining
/// pair first).
/// @param[in] P, Q  valid polygons with holes (polygon_with_holes_problem()), as many holes each.
/// @return perm with perm[i] = the index of Q's hole matched to P's hole i.
/// @throws InvalidInput if the numbers of holes differ.
std::vector<int> match_holes(const PolygonWithHoles& P, const PolygonWithHoles& Q);

}  // namespace morphkit
