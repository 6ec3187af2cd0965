// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/frame_posture.h"

#include <algorithm>

#include "core/errors.h"

namespace morphkit {

JointCamera frame_posture(const Skeleton& posture, int width, int height, double pad, double fill) {
  if (width < 1 || height < 1) throw InvalidInput("frame_posture: picture size must be positive");
  if (!(pad >= 0) || !(fill > 0 && fill <= 1)) {
    throw InvalidInput("frame_posture: pad must be >= 0 and fill in (0, 1]");
  }
  if (!posture.allFinite()) throw InvalidInput("frame_posture: a joint is not finite");
  JointCamera unit;  // orthographic, scale 1: pixel = (x, -y)
  const Joints2 p = unit.project(posture);
  const Eigen::RowVector2d lo = p.colwise().minCoeff().array() - pad;
  const Eigen::RowVector2d hi = p.colwise().maxCoeff().array() + pad;
  const Eigen::RowVector2d size = hi - lo;
  if (!(size.minCoeff() > 0) || (p.colwise().maxCoeff() - p.colwise().minCoeff()).maxCoeff() <= 0) {
    throw InvalidInput("frame_posture: every joint is at one point");
  }
  JointCamera camera;
  camera.scale = fill * std::min(width / size.x(), height / size.y());
  const Eigen::Vector2d centre = (0.5 * (lo + hi)).transpose();
  camera.offset = Eigen::Vector2d(0.5 * (width - 1), 0.5 * (height - 1)) - camera.scale * centre;
  return camera;
}

CapsuleFigure capsule_figure(const JointCamera& camera) {
  CapsuleFigure figure;
  figure.limb_radius = 0.05 * camera.scale;
  figure.head_radius = 0.11 * camera.scale;
  return figure;
}

}  // namespace morphkit
