// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/gp_log_marginal_likelihood.h"

#include <cmath>

#include <Eigen/Cholesky>

#include "core/errors.h"
#include "core/geometry/pi.h"

namespace morphkit {

double gp_log_marginal_likelihood(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y,
                                  const GpHyperparameters& h, Eigen::VectorXd* gradient) {
  const Eigen::Index n = X.rows(), d = X.cols(), m = Y.cols();
  if (Y.rows() != n || h.w.size() != d || n == 0) {
    throw InvalidInput("gp_log_marginal_likelihood: mismatched shapes");
  }
  // The kernel is translation invariant; centring keeps the gradient's expansion of
  // (x_a - x_b)^2 free of cancellation.
  const Eigen::MatrixXd Xc = X.rowwise() - X.colwise().mean();
  GpHyperparameters shape = h;  // E_ab = exp(-1/2 d^T W d), the factor of theta0
  shape.theta0 = 1;
  shape.theta1 = 0;
  const Eigen::MatrixXd E = gp_kernel(Xc, Xc, shape);
  Eigen::MatrixXd K = ((h.theta0 * E.array()) + h.theta1).matrix();
  K.diagonal().array() += 1.0 / h.beta;
  const Eigen::LLT<Eigen::MatrixXd> llt(K);
  if (llt.info() != Eigen::Success) {
    throw SolverError("GP covariance matrix is not positive definite");
  }
  const Eigen::MatrixXd alpha = llt.solve(Y);
  const double log_det = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  const double lml = -0.5 * (Y.array() * alpha.array()).sum() - 0.5 * m * log_det -
                     0.5 * m * n * std::log(2.0 * kPi);
  if (!gradient) return lml;

  const Eigen::MatrixXd K_inv = llt.solve(Eigen::MatrixXd::Identity(n, n));
  const Eigen::MatrixXd A = alpha * alpha.transpose() - static_cast<double>(m) * K_inv;
  const Eigen::MatrixXd M = (A.array() * E.array()).matrix();
  gradient->resize(3 + d);
  (*gradient)[0] = 0.5 * h.theta0 * M.sum();
  (*gradient)[1] = 0.5 * h.theta1 * A.sum();
  (*gradient)[2] = -0.5 / h.beta * A.trace();
  // sum_ab M_ab (x_ak - x_bk)^2 = 2 sum_a x_ak^2 r_a - 2 x_k^T M x_k, r the row sums of M.
  const Eigen::VectorXd r = M.rowwise().sum();
  const Eigen::MatrixXd MX = M * Xc;
  for (Eigen::Index k = 0; k < d; ++k) {
    const double s =
        2.0 * Xc.col(k).array().square().matrix().dot(r) - 2.0 * Xc.col(k).dot(MX.col(k));
    (*gradient)[3 + k] = -0.25 * h.theta0 * h.w[k] * s;
  }
  return lml;
}

}  // namespace morphkit
