// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The camera that takes Kinect joints (metres, y up) into a silhouette's pixel frame (x right,
/// y down), and its least-squares fit from joints whose pixels are known (e.g. the calibration
/// skeleton drawn on the calibration silhouette).
#include <Eigen/Core>

#include "core/posture/skeleton.h"

namespace morphkit {

/// kJointCount by 2: row j = joint j in pixels (x right, y down).
using Joints2 = Eigen::Matrix<double, kJointCount, 2>;

enum class CameraModel {
  orthographic,  ///< pixel = scale * (x, -y) + offset; scale in pixels per metre
  pinhole,       ///< pixel = scale * (x / z, -y / z) + offset; scale = focal length in pixels
};

struct JointCamera {
  CameraModel model = CameraModel::orthographic;
  double scale = 1;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  ///< pixels (the principal point for pinhole)

  /// One point in Kinect camera space (metres) to pixels. @throws InvalidInput if pinhole and
  /// p.z() <= 0.
  Eigen::Vector2d project(const Eigen::Vector3d& p) const;
  /// Every joint of s. @throws InvalidInput naming the joint if pinhole and its z <= 0.
  Joints2 project(const Skeleton& s) const;
};

/// Least-squares camera of the given model mapping posture onto pixels over all 20 joints,
/// closed form: with fixed_scale > 0 only the offset is fitted (the mean residual); otherwise
/// scale and offset minimise sum_j |project(joint j) - pixel j|^2 (a 3-unknown linear problem).
/// @throws InvalidInput if an input is not finite, fixed_scale < 0, a pinhole joint has z <= 0,
///   the fit is degenerate (all joints project to one point) or the fitted scale is not positive
///   (e.g. a mirrored skeleton).
JointCamera fit_joint_camera(const Skeleton& posture, const Joints2& pixels, CameraModel model,
                             double fixed_scale = 0);

/// Root mean square over the 20 joints of |camera.project(joint j) - pixel j|, in pixels.
double camera_rms_residual(const JointCamera& camera, const Skeleton& posture,
                           const Joints2& pixels);

}  // namespace morphkit
