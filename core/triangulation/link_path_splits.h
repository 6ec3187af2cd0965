// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/triangulation/pair_split.h"
#include "core/triangulation/sub_polygon_pair.h"

namespace morphkit {

/// Splits of a sub-polygon pair by a diagonal of one polygon and a link path between the same
/// vertices in the other (thesis 3.2, eq. 3.2), for pairs without a common diagonal; best first by
/// ranks_before(). Chords with one end reflex in either polygon are tried best angle first: a
/// 2-link path over the candidate bends of PolygonVisibility for up to 48 chords, else a
/// minimum-link path (find_link_path(), at most 64 links) for up to 4. A split's score is the
/// smallest of the chord's angle, the path's quality and the clearances of chord and links.
/// Progress: a chord in the polygon with fewer reflex vertices that resolves a reflex vertex there
/// (both parts of its angle below pi) leaves each child with fewer reflex vertices in that polygon,
/// so min(reflex of source, reflex of target) falls with every such split (link paths add reflex
/// bends to the other polygon only): these have sure_progress and rank first. Others are kept only
/// if both children have fewer vertices than the pair.
/// @param[in] pair  the sub-polygon pair; only the sight lines of its candidates are read
/// @param[in] judge_children  re-rank the 4 best by the vertices of their children that have a
///   Steiner-free solution (`solved`; builds both children's SteinerFreeTable)
/// @throws InvalidInput if a polygon or, with judge_children, a child cannot be triangulated.
std::vector<PairSplit> link_path_splits(const SubPolygonPair& pair, bool judge_children);

}  // namespace morphkit
