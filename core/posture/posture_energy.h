// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>

namespace morphkit {

/// Weights of thesis eq. 5.22 (defaults 0.6 / 0.2 / 0.2, as in the thesis); a weight of 0 drops
/// its term (the ablation of Table 5.5).
struct PostureEnergyWeights {
  double spatial = 0.6;      ///< w_S
  double temporal = 0.2;     ///< w_T
  double reliability = 0.2;  ///< w_R
};

/// The terms of one joint's energy in model space (metres), as functions of its offset y (1 by 3):
///   E(y) = w_S |y - mu|^2 + w_T |y - y_T|^2 + w_R r^2 |y|^2
/// with mu the spatial prediction (eqs. 5.7, 5.13), y_T = 2 M_{t-1} - M_{t-2} - X_t the constant
/// velocity offset (eq. 5.20) and r the joint's reliability (eq. 5.21). E_S is written as a squared
/// distance (the negative log of N(mu, sigma^2 I) times 2 sigma^2) so that the three weights
/// compare metres with metres; a 1/sigma^2 factor would make E_S 10^2-10^4 times stronger.
struct JointEnergy {
  Eigen::RowVector3d spatial_mean = Eigen::RowVector3d::Zero();  ///< mu
  bool has_temporal = false;  ///< false for the first two frames: no E_T
  Eigen::RowVector3d temporal_offset = Eigen::RowVector3d::Zero();  ///< y_T
  double reliability = 1;                                           ///< r in [0, 1]
};

/// E(y) as above.
double posture_energy(const JointEnergy& e, const PostureEnergyWeights& w,
                      const Eigen::RowVector3d& y);

/// The exact minimiser of E: every term is quadratic in y, so
/// y = (w_S mu + w_T y_T) / (w_S + w_T + w_R r^2); y = 0 if the denominator is 0.
/// @throws InvalidInput if a weight is negative or not finite.
Eigen::RowVector3d minimise_posture_energy(const JointEnergy& e, const PostureEnergyWeights& w);

}  // namespace morphkit
