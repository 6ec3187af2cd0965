// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/normalisation.h"

#include <cmath>

#include "core/errors.h"

namespace morphkit {

Normalisation Normalisation::of(const Skeleton& s) {
  // Hips and shoulders together: either alone degenerates in some poses (a twisted torso).
  const Eigen::RowVector3d axis = (s.row(16) - s.row(12)) + (s.row(8) - s.row(4));
  if (std::hypot(axis.x(), axis.z()) < 1e-9 || !s.allFinite()) {
    throw InvalidInput("cannot normalise a skeleton whose hip and shoulder axes are vertical");
  }
  Normalisation n;
  n.translation = s.row(0);
  n.yaw = std::atan2(axis.z(), axis.x());
  return n;
}

Eigen::Matrix3d Normalisation::rotation() const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

Skeleton Normalisation::apply(const Skeleton& s) const {
  return (s.rowwise() - translation) * rotation().transpose();
}

Skeleton Normalisation::invert(const Skeleton& n) const {
  return (n * rotation()).rowwise() + translation;
}

}  // namespace morphkit
