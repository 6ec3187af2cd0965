// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/geometry/polygon_with_holes.h"

namespace morphkit {

/// Penalty added to the cost of matching two parts whose numbers of holes differ: larger than any
/// geometric cost of parts of one shape, so a matching of equal hole counts wins when one exists.
constexpr double kHoleCountPenalty = 100.0;

/// Which part of Q corresponds to each part of P, by position, size and shape. Each part is
/// described in its shape's frame: the centroid of its outer loop minus the area-weighted mean
/// of every outer loop's centroid, divided by r = sqrt(summed |outer area|); its size
/// sqrt(|outer area|) / r; and its roundness 4 pi |outer area| / perimeter^2 (1 for a disc).
/// The cost of a pair is the squared distance of the centroids plus the squared differences of
/// size and roundness, plus kHoleCountPenalty if the hole counts differ; the matching minimises
/// the summed cost (min_cost_assignment()).
/// @param[in] P, Q  as many parts each, every outer loop simple.
/// @return perm with perm[i] = the index of Q's part matched to P's part i.
/// @throws InvalidInput if the numbers of parts differ.
std::vector<int> match_parts(const std::vector<PolygonWithHoles>& P,
                             const std::vector<PolygonWithHoles>& Q);

}  // namespace morphkit
