// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/gp_kernel.h"

namespace morphkit {

Eigen::MatrixXd gp_kernel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                          const GpHyperparameters& h) {
  const Eigen::ArrayXd s = h.w.array().sqrt();
  const Eigen::MatrixXd As = A * s.matrix().asDiagonal(), Bs = B * s.matrix().asDiagonal();
  Eigen::MatrixXd d2 = (-2.0 * As * Bs.transpose()).colwise() + As.rowwise().squaredNorm();
  d2.rowwise() += Bs.rowwise().squaredNorm().transpose();
  return (h.theta0 * (-0.5 * d2.array().max(0.0)).exp() + h.theta1).matrix();
}

}  // namespace morphkit
