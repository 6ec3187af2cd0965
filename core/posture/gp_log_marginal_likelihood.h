// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include "core/posture/gp_kernel.h"

namespace morphkit {

/// Log marginal likelihood of thesis eq. 5.6 summed over the m output columns (they share K):
/// sum_c -1/2 Y_c^T K^-1 Y_c - m/2 log|K| - m n/2 log(2 pi), K from eq. 5.5 on X.
/// @param X  n by d inputs; Y  n by m targets.
/// @param gradient  if not null, receives the analytic gradient with respect to the log
///   parameters (log theta0, log theta1, log beta, log w_1 .. log w_d), length 3 + d:
///   dL/dp = 1/2 tr((alpha alpha^T - m K^-1) dK/dp).
/// @throws InvalidInput on mismatched shapes; SolverError if K is not positive definite.
double gp_log_marginal_likelihood(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y,
                                  const GpHyperparameters& h, Eigen::VectorXd* gradient = nullptr);

}  // namespace morphkit
