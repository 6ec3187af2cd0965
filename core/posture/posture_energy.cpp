// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/posture_energy.h"

#include <cmath>

#include "core/errors.h"

namespace morphkit {

namespace {

void check(const JointEnergy& e, const PostureEnergyWeights& w) {
  for (double v : {w.spatial, w.temporal, w.reliability}) {
    if (!(v >= 0) || !std::isfinite(v)) throw InvalidInput("energy weights must be >= 0");
  }
  for (double v : {e.spatial_variance, e.temporal_variance, e.observation_variance}) {
    if (!(v > 0) || !std::isfinite(v)) throw InvalidInput("energy variances must be > 0");
  }
}

}  // namespace

double posture_energy(const JointEnergy& e, const PostureEnergyWeights& w,
                      const Eigen::RowVector3d& y) {
  check(e, w);
  double energy =
      w.spatial / e.spatial_variance * (y - e.spatial_mean).squaredNorm() +
      w.reliability * e.reliability * e.reliability / e.observation_variance * y.squaredNorm();
  if (e.has_temporal)
    energy += w.temporal / e.temporal_variance * (y - e.temporal_offset).squaredNorm();
  return energy;
}

Eigen::RowVector3d minimise_posture_energy(const JointEnergy& e, const PostureEnergyWeights& w) {
  check(e, w);
  const double a = w.spatial / e.spatial_variance;
  const double b = e.has_temporal ? w.temporal / e.temporal_variance : 0.0;
  const double c = w.reliability * e.reliability * e.reliability / e.observation_variance;
  const double denominator = a + b + c;
  if (!(denominator > 0)) return Eigen::RowVector3d::Zero();
  Eigen::RowVector3d numerator = a * e.spatial_mean;
  if (e.has_temporal) numerator += b * e.temporal_offset;
  return numerator / denominator;
}

}  // namespace morphkit
