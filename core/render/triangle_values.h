// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The per-triangle quantity that morph-render --color-by shows.
#include <Eigen/Core>

#include "core/geometry/polygon.h"

namespace morphkit {

enum class ColorBy {
  rotation,    ///< the frame's per-triangle rotation, radians, counter-clockwise positive
  distortion,  ///< sigma_1 / sigma_2 of the affine map source triangle -> frame triangle (>= 1)
  depth,       ///< the morph's per-triangle depth (larger in front)
};

/// #F values of `what` for one frame (thesis Fig. 4.5-4.6). Distortion is NaN for a triangle
/// that is degenerate or inverted in the frame (the same measure as frame_quality()).
/// @param source     #V by 2 source vertices.  @param frame  #V by 2 frame vertices.
/// @param F          #F by 3 triangles.        @param rotations, depth  #F each, or empty.
/// @throws InvalidInput if the sizes differ or the values asked for are absent (empty).
Eigen::VectorXd triangle_values(ColorBy what, const Points2& source, const Points2& frame,
                                const Triangles& F, const Eigen::VectorXd& rotations,
                                const Eigen::VectorXd& depth);

}  // namespace morphkit
