// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include "core/posture/skeleton.h"

namespace morphkit {

/// Posture normalisation (thesis 5.1): removes the global translation (HipCenter goes to the
/// origin) and the rotation about the vertical y axis (the left-to-right axis of the hips plus
/// shoulders, projected on the floor, becomes +x). apply() and invert() are exact inverses up to
/// rounding, and the same transform can be applied to another frame (the paired mocap frame is
/// normalised with the Kinect frame's transform so that their offset stays meaningful).
class Normalisation {
public:
  /// The transform that normalises `s`.
  /// @throws InvalidInput if the hip and shoulder axes have no horizontal extent (< 1e-9 m).
  static Normalisation of(const Skeleton& s);

  Skeleton apply(const Skeleton& s) const;   ///< camera space -> normalised space
  Skeleton invert(const Skeleton& n) const;  ///< normalised space -> camera space

  Eigen::RowVector3d translation = Eigen::RowVector3d::Zero();  ///< removed offset, metres
  double yaw = 0;  ///< removed rotation about +y, radians

private:
  Eigen::Matrix3d rotation() const;  // maps camera directions to normalised directions
};

}  // namespace morphkit
