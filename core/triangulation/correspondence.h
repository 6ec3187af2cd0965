// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>
#include <vector>

#include "core/geometry/polygon.h"

namespace morphkit {

/// A pair of corresponding vertex indices, one into each input polygon.
struct AnchorPair {
  int source = 0;
  int target = 0;
};

/// The result of matching two polygons' boundaries.
struct Correspondence {
  Points2 source;        ///< #N by 2 resampled source, in the source's input orientation
  Points2 target;        ///< #N by 2 resampled target; row i corresponds to row i of source;
                         ///< always the same orientation as `source`
  std::string method;    ///< "identity", "anchors" or "automatic"
  int target_shift = 0;  ///< automatic: target row 0 is sample `target_shift` of the target
                         ///< resampled from its vertex 0 (after any reversal)
  bool target_reversed = false;  ///< the input target had the opposite orientation and was
                                 ///< traversed backwards to match the source
  double cost = 0.0;             ///< automatic: mean squared distance of the chosen alignment, in
                                 ///< normalised units (centroid 0, RMS radius 1); 0 for anchors
};

/// Resamples both boundaries to N points by arc length between consecutive anchors (thesis 4.3.3).
/// Anchors are kept as vertices (exactly), the first anchor becomes row 0, and the span from anchor
/// k to anchor k+1 gets a share of the n points proportional to the mean of its relative arc length
/// in P and in Q (at least 1: the anchor itself). Other samples lie on the boundary at equal arc
/// length steps within the span; original vertices are not necessarily kept.
/// @param[in] P, Q     source and target polygons (#P, #Q by 2), simple. If their orientations
///   differ, Q is traversed backwards (target_reversed); anchor indices always refer to Q's rows.
/// @param[in] anchors  at least 1 pair; indices in range; strictly cyclically increasing along both
///   polygons in the source's orientation, starting from anchor 0.
/// @param[in] n        output vertex count; must be >= max(3, anchors.size()).
/// @throws InvalidInput for a non-simple P or Q, out-of-range (names the anchor and index) or
///   out-of-cyclic-order anchors, n too small, or a resampled polygon that is not simple (too few
///   points for a thin feature).
Correspondence resample_with_anchors(const Points2& P, const Points2& Q,
                                     const std::vector<AnchorPair>& anchors, int n);

/// Resamples both boundaries to n points at equal arc-length steps from their vertex 0 and chooses
/// the cyclic shift of the target minimising the mean squared distance between corresponding points
/// after normalising each polygon's centroid and RMS scale (no rotation). O(n^2).
/// Only orientation-preserving matches are tried: a mirrored correspondence would give polygons of
/// opposite orientation, which cannot be triangulated compatibly. So Q is reversed only when its
/// orientation differs from P's (target_reversed), and both outputs have P's orientation.
/// @throws InvalidInput for a non-simple P or Q, n < 3, or a resampled polygon that is not simple.
Correspondence automatic_correspondence(const Points2& P, const Points2& Q, int n);

}  // namespace morphkit
