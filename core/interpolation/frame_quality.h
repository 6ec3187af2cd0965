// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Quality of one interpolated frame against the source mesh.
#include "core/geometry/polygon.h"

namespace morphkit {

/// Per-frame metrics for reports and tests. Distortion of a triangle is sigma_1 / sigma_2 of the
/// affine map B_f from its source triangle to its frame triangle (1 for a rotation or uniform
/// scaling; infinite for a degenerate frame triangle).
struct FrameQuality {
  int inverted = 0;            ///< triangles with signed area <= 0 in the frame
  double min_angle = 0;        ///< smallest corner angle in the frame, degrees
  double max_distortion = 1;   ///< largest sigma_1 / sigma_2 over triangles
  double mean_distortion = 1;  ///< mean sigma_1 / sigma_2 over non-inverted triangles
  double min_singular = 1;     ///< smallest sigma_2 over triangles
  double max_singular = 1;     ///< largest sigma_1 over triangles
  double area_ratio = 1;       ///< total signed frame area / total source area
};

/// @param source  #V by 2 source vertices, every triangle of F with positive area.
/// @param frame   #V by 2 vertices of the frame.
/// @param F       #F by 3 counter-clockwise triangles, at least one.
/// @throws InvalidInput if the sizes differ, F is empty or an index is out of range.
FrameQuality frame_quality(const Points2& source, const Points2& frame, const Triangles& F);

}  // namespace morphkit
