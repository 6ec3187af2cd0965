// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A candidate split of a sub-polygon pair and the order in which the decomposition of
/// compatible_triangulation() tries them (internal to the triangulation code).
#include <array>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/triangulation/sub_polygon_pair.h"

namespace morphkit {

/// Splits whose smallest created angle is below this (radians) are numerically unsafe: rejected.
constexpr double kMinSplitAngle = 1e-11;

/// A chord a-b of a sub-polygon pair: a diagonal of both polygons (thesis eq. 3.1), or a diagonal
/// of one polygon matched by a link path in the other (eq. 3.2).
struct PairSplit {
  double score = -1.0;    ///< smallest angle (radians) the split creates, capped by clearances
  int a = -1, b = -1;     ///< local indices of the chord's ends, a the one with the smaller id
  int path_polygon = -1;  ///< -1: a diagonal of both; else the polygon (0, 1) with the link path
  /// The link path's Steiner points in both polygons, from a to b: the bends in path_polygon, the
  /// same fractions of the path's length along the straight chord in the other (eq. 3.2).
  std::array<std::vector<Vec2>, 2> steiner;
  int links = 1;  ///< links of the path (1 for a common diagonal)
  /// True when the split is guaranteed to reduce min(reflex vertices of source, of target); see
  /// link_path_splits().
  bool sure_progress = true;
  int solved = 0;  ///< vertices of the children that have a Steiner-free solution
};

/// Is x tried before y? Sure progress first, then fewer links, more solved vertices, a larger
/// score, and the smaller chord key (SubPolygonPair::chord_key), so that ties are broken the same
/// whichever polygon is the source. Splits of one chord with link paths in different polygons tie.
bool ranks_before(const PairSplit& x, const PairSplit& y, const SubPolygonPair& pair);

}  // namespace morphkit
