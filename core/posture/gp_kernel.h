// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>

namespace morphkit {

/// Hyper-parameters Phi of the kernel of thesis eq. 5.5,
/// k(a, b) = theta0 exp(-1/2 (a - b)^T W (a - b)) + theta1 + delta_ab / beta, W = diag(w).
struct GpHyperparameters {
  double theta0 = 1;  ///< signal variance, m^2
  double theta1 = 0;  ///< constant (bias) variance, m^2
  double beta = 1e4;  ///< noise precision, 1/m^2
  Eigen::VectorXd w;  ///< d ARD weights (inverse squared length scales), 1/m^2, all > 0
};

/// The kernel matrix between the rows of A (#A by d) and B (#B by d), without the noise term
/// delta_ab / beta (the caller adds it on the diagonal of a training matrix).
Eigen::MatrixXd gp_kernel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                          const GpHyperparameters& h);

}  // namespace morphkit
