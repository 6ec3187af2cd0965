// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/triangulation/optimal_pair_triangulation.h"
#include "core/triangulation/pair_split.h"
#include "core/triangulation/sub_polygon_pair.h"

namespace morphkit {

/// The common valid diagonals of a sub-polygon pair (thesis eq. 3.1), best first by ranks_before():
/// chords that both polygons see (SubPolygonPair::sight_lines) with one end reflex in either
/// polygon, not a polygon edge, and score (the smallest angle they create at their ends in either
/// polygon) above kMinSplitAngle. The 16 first by ranks_before() are kept, their score is then
/// capped by their chord_clearance() in both polygons, and they are ranked again.
/// @param[in] pair   the sub-polygon pair; only the sight lines of its candidates are read
/// @param[in] table  its Steiner-free table, or null: with one, `solved` counts the vertices of the
///                   larger side of the chord that has a Steiner-free solution
/// @return empty when the polygons share no such diagonal. A chord with two reflex ends may be
///   listed twice (both copies equal).
std::vector<PairSplit> common_diagonal_splits(const SubPolygonPair& pair,
                                              const SteinerFreeTable* table);

}  // namespace morphkit
