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
  std::string method;    ///< "identity", "anchors", "automatic" or "features"
  int target_shift = 0;  ///< automatic: target row 0 is sample `target_shift` of the target
                         ///< resampled from its vertex 0 (after any reversal)
  bool target_reversed = false;  ///< the input target had the opposite orientation and was
                                 ///< traversed backwards to match the source
  double cost = 0.0;             ///< automatic: mean squared distance of the chosen alignment, in
                                 ///< normalised units (centroid 0, RMS radius 1); features: mean
                                 ///< matching cost of the alignment (FeatureCorrespondenceOptions);
                                 ///< 0 for identity and anchors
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

/// Weights of feature_correspondence()'s matching cost. The cost of matching source sample i to
/// target sample j is |p_i - q_j|^2 (positions normalised to centroid 0 and RMS radius 1, no
/// rotation) + tangent_weight (1 - cos(angle between the boundary tangents)) + turning_weight
/// (t_i - t_j)^2, where t is the boundary's turning angle over +-2% of its length, divided by pi
/// (1 at the tip of a thin protrusion, -1 at the bottom of a thin notch).
struct FeatureCorrespondenceOptions {
  int samples = 0;                ///< dense samples per boundary; 0 is 8 n within [512, 1024]
  double tangent_weight = 0.5;    ///< >= 0
  double turning_weight = 1.0;    ///< >= 0
  double stretch_penalty = 0.01;  ///< added per step that advances one boundary twice as fast
};

/// Matches two boundaries by their shape rather than by arc length alone: both are sampled densely
/// at equal arc length, and a cyclic dynamic-programming alignment (dynamic time warping with the
/// steps (1,1), (1,2) and (2,1), so one boundary never runs more than twice as fast as the other)
/// minimises the summed matching cost of FeatureCorrespondenceOptions over every cyclic start of
/// the target. Protrusions are thereby matched with protrusions (arms with wings, legs with tail
/// fins) where arc length would match an arm with a fuselage. Every node of the alignment
/// is a point of a piecewise-linear map between the two arc-length parameters, and the n output
/// points are taken at equal steps of the mean of the two parameters (source row 0 is P's vertex 0
/// exactly; every point lies on its input boundary).
/// Only orientation-preserving matches are tried, as in automatic_correspondence().
/// @param[in] P, Q  source and target polygons (#P, #Q by 2), simple
/// @param[in] n     output vertex count, >= 3
/// @return method "features"; cost is the alignment's mean matching cost
/// @throws InvalidInput for a non-simple P or Q, n < 3, negative weights, or a resampled polygon
///   that is not simple.
Correspondence feature_correspondence(const Points2& P, const Points2& Q, int n,
                                      const FeatureCorrespondenceOptions& options = {});

}  // namespace morphkit
