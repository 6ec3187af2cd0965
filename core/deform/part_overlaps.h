// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "core/geometry/polygon.h"

namespace morphkit {

/// The pairs (a < b) of parts whose triangles overlap by more than `min_area` in total (units of
/// V squared), sorted: where a renderer's far-to-near order matters. Candidate pairs come from a
/// TriangleGrid of cell size `cell` (bounding boxes that overlap), then exact clipped
/// intersection areas (triangle_intersection_area()) are summed per pair of parts, stopping for a
/// pair once it exceeds min_area. Triangles of either orientation (a folded one is reoriented).
/// @param V  #V by 2 vertices, finite; F  #F by 3 triangles; part  #F part index >= 0 of each.
/// @throws InvalidInput on a size mismatch, a negative part, a non-finite V or an index out of
///   range.
std::vector<std::pair<int, int>> part_overlaps(const Points2& V, const Triangles& F,
                                               const Eigen::VectorXi& part, double cell,
                                               double min_area);

}  // namespace morphkit
