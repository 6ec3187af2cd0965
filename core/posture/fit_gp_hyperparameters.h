// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include "core/posture/gp_kernel.h"

namespace morphkit {

struct GpFitOptions {
  /// L-BFGS-B iterations at most per fit; with S = 50 most local fits use all of them (the
  /// likelihood keeps creeping up), which bounds the training time.
  int max_iterations = 50;
  double epsilon = 1e-4;  ///< stop when the projected gradient norm is below this
};

struct GpHyperparameterFit {
  GpHyperparameters h;        ///< the best hyper-parameters seen
  double log_likelihood = 0;  ///< eq. 5.6 at h
  int iterations = 0;         ///< L-BFGS-B iterations (max_iterations if the line search gave up)
};

/// Maximises the log marginal likelihood of eq. 5.6 (gp_log_marginal_likelihood(), analytic
/// gradient) over the log parameters p = (log theta0, log theta1, log beta, log w_1 .. log w_k)
/// by L-BFGS-B, box-bounded so that tiny local models cannot collapse: theta0 and theta1 in
/// 1e-10..10 m^2, beta in 1..1e8 (noise std 0.1 mm..1 m), every w in 1e-4..1e6 (length scales
/// 1 mm..100 m). k = d gives one ARD weight per input dimension; k = 1 (with d > 1) one weight
/// shared by every dimension (W = w I; the gradient of log w is the sum of the ARD ones). A failed
/// line search keeps the best point seen.
/// @param X  n >= 1 by d inputs; Y  n by m targets.
/// @param start  3 + k log parameters to start from, clamped to the bounds.
/// @throws InvalidInput on mismatched shapes or a start of another length; SolverError if no
///   evaluated point had a finite likelihood.
GpHyperparameterFit fit_gp_hyperparameters(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y,
                                           const Eigen::VectorXd& start,
                                           const GpFitOptions& options = {});

}  // namespace morphkit
