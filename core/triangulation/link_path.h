// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/geometry/vec2.h"
#include "core/triangulation/polygon_visibility.h"

namespace morphkit {

/// A polyline from polygon vertex `from` to vertex `to` whose bends lie strictly inside the
/// polygon.
struct LinkPath {
  std::vector<Vec2>
      bends;  ///< interior bend points, in order from `from` to `to`; empty = none found
  /// The smallest angle (radians) the path makes with the boundary or at a bend, capped by its
  /// shortest link as a fraction of its length; larger is better.
  double quality = 0.0;
  bool found() const { return !bends.empty(); }
};

/// Minimum-link path between two vertices of a polygon, over the candidate bend points of
/// `visibility` (breadth first over sight lines, so the number of links is minimal among paths
/// whose bends are candidates; thesis 3.2 after Baxter et al. 2009). Among paths with the fewest
/// links the one of best `quality` is kept, and the path is simple.
/// @param[in] polygon     the counter-clockwise polygon that `visibility` was built on
/// @param[in] max_links   give up beyond this many links (returns an empty path)
LinkPath find_link_path(const std::vector<Vec2>& polygon, const PolygonVisibility& visibility,
                        int from, int to, int max_links);

/// Best 2-link path (one bend) between `from` and `to`, using precomputed candidate sight lines.
LinkPath best_two_link_path(const std::vector<Vec2>& polygon, const PolygonVisibility& visibility,
                            int from, int to, const CandidateBits& seen_from,
                            const CandidateBits& seen_to);

}  // namespace morphkit
