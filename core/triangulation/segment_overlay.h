// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The planar subdivision made by a set of segments: every crossing becomes a vertex.
#include <array>
#include <vector>

#include "core/geometry/vec2.h"

namespace morphkit {

/// Result of segment_overlay().
struct SegmentOverlay {
  /// the input points, then one point per proper crossing of two segments
  std::vector<Vec2> points;
  /// the bounded faces: vertex loops (indices into points), counter-clockwise, each with positive
  /// signed area (in doubles); every vertex lying on a face's side is in its loop
  std::vector<std::vector<int>> faces;
  int crossings = 0;        ///< points added at proper crossings
  int unbounded_faces = 0;  ///< faces traced with non-positive area (1 for a connected overlay)
};

/// Distance, relative to the diagonal of the points' bounding box, within which an end of one
/// segment counts as lying on another (a Steiner point computed on a chord of a polygon is off
/// the chord by rounding only).
constexpr double kOnSegmentTolerance = 1e-9;

/// Overlays segments between points: segments are split at every end of another segment that
/// lies on them (exact orientation tests, so touching and collinear overlaps are found exactly;
/// an end within kOnSegmentTolerance of a segment, and farther from its ends, also counts) and at
/// every proper crossing (a new point, computed in doubles, unless a point within the tolerance is
/// already there: then the segments pass through that one), the pieces are merged (a
/// piece shared by two segments is one edge) and the faces of the planar graph are traced with
/// the edges around each vertex in angular order.
/// @param[in] points    distinct points (no two equal)
/// @param[in] segments  index pairs into points, two distinct ends each, no pair listed twice
/// @return the points and the faces; when the segments form a connected graph, the faces tile the
///   region it encloses and exactly one traced face is unbounded. O(S^2) in the worst case, sorted
///   by x so that far segments are not compared.
SegmentOverlay segment_overlay(const std::vector<Vec2>& points,
                               const std::vector<std::array<int, 2>>& segments);

}  // namespace morphkit
