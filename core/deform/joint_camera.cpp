// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/joint_camera.h"

#include <cmath>
#include <string>

#include "core/errors.h"

namespace morphkit {
namespace {

// The camera-independent part of the projection: (x, -y) or (x / z, -y / z), so that
// pixel = scale * image_plane + offset is linear in the unknowns for both models.
Eigen::Vector2d image_plane(CameraModel model, const Eigen::Vector3d& p, int joint) {
  if (model == CameraModel::orthographic) return {p.x(), -p.y()};
  if (!(p.z() > 0)) {
    const std::string name =
        joint >= 0 ? "joint '" + std::string(kJointNames[joint]) + "'" : std::string("point");
    throw InvalidInput(name + " has z = " + std::to_string(p.z()) +
                       " <= 0: it is not in front of the pinhole camera");
  }
  return {p.x() / p.z(), -p.y() / p.z()};
}

Joints2 image_plane(CameraModel model, const Skeleton& s) {
  Joints2 q;
  for (int j = 0; j < kJointCount; ++j) q.row(j) = image_plane(model, s.row(j).transpose(), j);
  return q;
}

}  // namespace

Eigen::Vector2d JointCamera::project(const Eigen::Vector3d& p) const {
  return scale * image_plane(model, p, -1) + offset;
}

Joints2 JointCamera::project(const Skeleton& s) const {
  Joints2 q = scale * image_plane(model, s);
  q.rowwise() += offset.transpose();
  return q;
}

JointCamera fit_joint_camera(const Skeleton& posture, const Joints2& pixels, CameraModel model,
                             double fixed_scale) {
  if (!posture.allFinite() || !pixels.allFinite()) {
    throw InvalidInput("camera fit: joints or pixels are not finite");
  }
  if (!(fixed_scale >= 0) || !std::isfinite(fixed_scale)) {
    throw InvalidInput("camera fit: fixed scale " + std::to_string(fixed_scale) +
                       " must be positive (or 0 to fit it)");
  }
  const Joints2 q = image_plane(model, posture);
  JointCamera camera;
  camera.model = model;
  const Eigen::RowVector2d q_mean = q.colwise().mean(), p_mean = pixels.colwise().mean();
  if (fixed_scale > 0) {
    camera.scale = fixed_scale;
  } else {
    // Centred normal equation of pixel = s q + o: s = <q - q_mean, p - p_mean> / |q - q_mean|^2.
    const Joints2 qc = q.rowwise() - q_mean, pc = pixels.rowwise() - p_mean;
    const double spread = qc.squaredNorm();
    const double extent = q.cwiseAbs().maxCoeff();
    if (!(spread > 1e-24 * std::max(1.0, extent * extent) * kJointCount)) {
      throw InvalidInput("camera fit is degenerate: all joints project to one point");
    }
    camera.scale = (qc.array() * pc.array()).sum() / spread;
    if (!(camera.scale > 0)) {
      throw InvalidInput("camera fit gives scale " + std::to_string(camera.scale) +
                         " <= 0 (is the skeleton mirrored or upside down?)");
    }
  }
  camera.offset = (p_mean - camera.scale * q_mean).transpose();
  return camera;
}

double camera_rms_residual(const JointCamera& camera, const Skeleton& posture,
                           const Joints2& pixels) {
  return std::sqrt((camera.project(posture) - pixels).rowwise().squaredNorm().mean());
}

}  // namespace morphkit
