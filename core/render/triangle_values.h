// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The per-triangle quantity that morph-render --color-by shows.
#include <Eigen/Core>

#include "core/geometry/polygon.h"
#include "core/geometry/triangle_layers.h"

namespace morphkit {

enum class ColorBy {
  rotation,    ///< the frame's per-triangle rotation, radians, counter-clockwise positive
  distortion,  ///< sigma_1 / sigma_2 of the affine map source triangle -> frame triangle (>= 1)
  depth,       ///< the morph's per-triangle depth (larger in front)
  part,        ///< the morph's per-triangle part index (pose-deform's body parts)
};

/// #F values of `what` for one frame (thesis Fig. 4.5-4.6). Distortion is NaN for a triangle
/// that is degenerate or inverted in the frame (the same measure as frame_quality()).
/// @param source     #V by 2 source vertices.  @param frame  #V by 2 frame vertices.
/// @param F          #F by 3 triangles.        @param rotations  #F, or empty.
/// @param layers     the morph's optional per-triangle depth and parts.
/// @throws InvalidInput if the sizes differ or the values asked for are absent (empty).
Eigen::VectorXd triangle_values(ColorBy what, const Points2& source, const Points2& frame,
                                const Triangles& F, const Eigen::VectorXd& rotations,
                                const TriangleLayers& layers);

}  // namespace morphkit
