// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A synthetic human silhouette built from capsules around a 2D skeleton: the test and demo
/// stand-in for a camera silhouette, and, with joint depths, the ground-truth picture of an
/// occluded pose (which body part is in front at each pixel).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/deform/joint_camera.h"

namespace morphkit {

/// Sizes in pixels.
struct CapsuleFigure {
  double limb_radius = 7;  ///< radius of the arm, leg and neck capsules and the torso's rounding
  /// Half the torso width, measured from the HipCenter-ShoulderCenter axis. 0: the torso is the
  /// quad ShoulderLeft, ShoulderRight, HipRight, HipLeft (rounded by limb_radius).
  double torso_half_width = 0;
  double head_radius = 14;  ///< disc at the Head joint
};

struct SilhouetteMask {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  ///< width * height, row-major, 255 inside, 0 outside
  /// width * height, row-major: the body part (body_part.h) in front at each pixel, -1 for the
  /// background; empty unless joint depths were given.
  Eigen::VectorXi part;
};

/// Rasterises the figure: a capsule (disc swept along the segment) per arm, leg and neck bone,
/// the torso quad rounded by limb_radius, and a head disc. Pixel (c, r) is inside when its
/// centre (c, r) is inside a shape. With joint_depth (20 values, larger = nearer the camera) each
/// shape gets the mean depth of its joints and `part` records the nearest shape's part.
/// @throws InvalidInput if width or height is not positive, a radius is not positive, the torso
///   half width is negative, or a joint or depth is not finite.
SilhouetteMask render_capsule_silhouette(
    const Joints2& joints, int width, int height, const CapsuleFigure& figure = {},
    const Eigen::Matrix<double, kJointCount, 1>* joint_depth = nullptr);

}  // namespace morphkit
