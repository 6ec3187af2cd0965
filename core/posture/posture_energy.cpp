// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/posture_energy.h"

#include <cmath>

#include "core/errors.h"

namespace morphkit {

double posture_energy(const JointEnergy& e, const PostureEnergyWeights& w,
                      const Eigen::RowVector3d& y) {
  double energy = w.spatial * (y - e.spatial_mean).squaredNorm() +
                  w.reliability * e.reliability * e.reliability * y.squaredNorm();
  if (e.has_temporal) energy += w.temporal * (y - e.temporal_offset).squaredNorm();
  return energy;
}

Eigen::RowVector3d minimise_posture_energy(const JointEnergy& e, const PostureEnergyWeights& w) {
  for (double v : {w.spatial, w.temporal, w.reliability}) {
    if (!(v >= 0) || !std::isfinite(v)) throw InvalidInput("energy weights must be >= 0");
  }
  const double wt = e.has_temporal ? w.temporal : 0.0;
  const double denominator = w.spatial + wt + w.reliability * e.reliability * e.reliability;
  if (!(denominator > 0)) return Eigen::RowVector3d::Zero();
  Eigen::RowVector3d numerator = w.spatial * e.spatial_mean;
  if (e.has_temporal) numerator += wt * e.temporal_offset;
  return numerator / denominator;
}

}  // namespace morphkit
