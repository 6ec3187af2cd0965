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
  Points2 source;             ///< #N by 2 resampled source, counter-clockwise order kept from input
  Points2 target;             ///< #N by 2 resampled target; row i corresponds to row i of source
  std::string method;         ///< "identity", "anchors" or "automatic"
  int target_shift = 0;       ///< automatic: start index of the target after resampling
  bool target_reversed = false;  ///< automatic/anchors: target orientation was reversed to match
  double cost = 0.0;          ///< automatic: mean squared distance of the chosen alignment
};

/// Resamples both boundaries to N points by arc length between consecutive anchors (thesis 4.3.3).
/// Anchors are kept as vertices; they must appear in the same cyclic order in both polygons.
/// @param[in] P, Q     source and target polygons (#P, #Q by 2), same orientation.
/// @param[in] anchors  at least 1 pair; indices in range; strictly cyclically increasing in both.
/// @param[in] n        output vertex count; must be >= max(3, anchors.size()).
/// @throws InvalidInput for out-of-range or out-of-cyclic-order anchors, or n too small.
Correspondence resample_with_anchors(const Points2& P, const Points2& Q,
                                     const std::vector<AnchorPair>& anchors, int n);

/// Resamples both boundaries to n points by arc length and chooses the cyclic shift of the target
/// (both orientations tried) minimising the mean squared distance between corresponding points after
/// normalising each polygon's centroid and scale.
Correspondence automatic_correspondence(const Points2& P, const Points2& Q, int n);

}  // namespace morphkit
