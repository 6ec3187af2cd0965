// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/geometry/polygon_with_holes.h"

namespace morphkit {

/// One cut of compatible_cuts(): a path from a hole vertex to a vertex of another loop, drawn in
/// both shapes with the same number of bends (Steiner points).
struct CompatibleCut {
  int a = 0;            ///< input vertex on a hole (numbering of compatible_cuts())
  int b = 0;            ///< input vertex on another loop (the outer loop or another hole)
  Points2 source_path;  ///< #m by 2 bends from a to b in the source, m >= 0
  Points2 target_path;  ///< #m by 2 bends from a to b in the target
};

/// What compatible_cuts() did, for reports.
struct CompatibleCutStats {
  int straight_cuts = 0;  ///< cuts straight in both shapes (no Steiner point)
  int link_cuts = 0;      ///< cuts with bends in at least one shape
  int cut_steiner = 0;    ///< Steiner points on cuts (bends, and points splitting a straight side)
};

/// Compatible cuts of two shapes with holes: paths that are valid in both (inside the domain,
/// touching no loop and no other cut, leaving their end vertices into the domain), each input
/// vertex the end of at most one cut, two cuts per hole. The first cut of each hole joins it to
/// the outer loop or to a hole already joined (holes taken nearest first, Prim's order); the
/// second goes to a loop outside the hole's subtree of first cuts, at least a third of the hole's
/// vertices away from its first cut where possible. Every loop then has two edge-disjoint routes
/// to the outer loop, so the cuts split the domain into simple polygons, and because every cut
/// leaves its ends into the domain, the split is combinatorially the same in both shapes.
/// Each cut is the cheapest vertex pair (normalised length in source plus target) that is
/// straight in both shapes; failing that, straight in one shape and a link path in the other
/// (DomainPaths, the straight side then split evenly by as many Steiner points); failing that,
/// link paths in both (the one with fewer bends split on its longest segments to match).
/// Vertex numbering: the outer loop's rows, then each hole's rows in order.
/// @param[in] P, Q  valid polygons with holes (polygon_with_holes_problem()), equal numbers of
///   holes and of vertices per loop, row i of each loop of P corresponding to row i of Q's, each
///   loop of Q with the orientation of its counterpart in P.
/// @return 2 * #holes cuts. @throws SolverError if no valid cut is found for a hole (for example
///   every vertex that could end it is used by other cuts).
std::vector<CompatibleCut> compatible_cuts(const PolygonWithHoles& P, const PolygonWithHoles& Q,
                                           CompatibleCutStats* stats = nullptr);

}  // namespace morphkit
