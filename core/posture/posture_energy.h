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
///   E(y) = w_S |y - mu|^2 / s_S + w_T |y - y_T|^2 / s_T + w_R r^2 |y|^2 / s_O
/// with mu the spatial prediction (eqs. 5.7, 5.13), y_T the temporal target (the constant
/// velocity offset 2 M_{t-1} - M_{t-2} - X_t of eq. 5.20, damped by PostureCorrector) and r the
/// joint's reliability (eq. 5.21). Each term is the negative log of a Gaussian (times 2): E_S of
/// N(mu, s_S I), E_T of N(y_T, s_T I) and E_R of N(0, s_O / r^2 I), the observation's own error, so
/// the weights multiply precisions. With the variances at 1 (the defaults) the terms are plain
/// squared distances and the weights alone decide (the fixed 0.6 / 0.2 / 0.2 mix); PostureCorrector
/// fills in per-joint variances (PostureCorrectorOptions::precision_weights).
struct JointEnergy {
  Eigen::RowVector3d spatial_mean = Eigen::RowVector3d::Zero();  ///< mu
  bool has_temporal = false;  ///< false for the first two frames: no E_T
  Eigen::RowVector3d temporal_offset = Eigen::RowVector3d::Zero();  ///< y_T
  double reliability = 1;                                           ///< r in [0, 1]
  double spatial_variance = 1;      ///< s_S, m^2 per coordinate (> 0)
  double temporal_variance = 1;     ///< s_T, m^2 per coordinate (> 0)
  double observation_variance = 1;  ///< s_O, m^2 per coordinate (> 0), of a joint with r = 1
};

/// E(y) as above.
double posture_energy(const JointEnergy& e, const PostureEnergyWeights& w,
                      const Eigen::RowVector3d& y);

/// The exact minimiser of E: every term is quadratic in y, so with a = w_S / s_S, b = w_T / s_T
/// and c = w_R r^2 / s_O, y = (a mu + b y_T) / (a + b + c); y = 0 if the denominator is 0.
/// @throws InvalidInput if a weight is negative or not finite, or a variance is not > 0.
Eigen::RowVector3d minimise_posture_energy(const JointEnergy& e, const PostureEnergyWeights& w);

}  // namespace morphkit
