// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/gaussian_process.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Cholesky>

#include "core/errors.h"
#include "core/posture/fit_gp_hyperparameters.h"

namespace morphkit {

GaussianProcess::GaussianProcess(Eigen::MatrixXd X, Eigen::MatrixXd Y, GpHyperparameters h)
    : X_(std::move(X)), Y_(std::move(Y)), h_(std::move(h)) {
  if (X_.rows() < 1 || Y_.rows() != X_.rows() || h_.w.size() != X_.cols()) {
    throw InvalidInput("GaussianProcess: mismatched shapes");
  }
  Eigen::MatrixXd K = gp_kernel(X_, X_, h_);
  K.diagonal().array() += 1.0 / h_.beta;
  const Eigen::LLT<Eigen::MatrixXd> llt(K);
  if (llt.info() != Eigen::Success)
    throw SolverError("GP covariance matrix is not positive definite");
  L_ = llt.matrixL();
  alpha_ = llt.solve(Y_);
}

GaussianProcess GaussianProcess::fit(Eigen::MatrixXd X, Eigen::MatrixXd Y,
                                     const GpFitOptions& options, GpFitStats* stats) {
  const Eigen::Index n = X.rows(), d = X.cols();
  if (n < 1 || Y.rows() != n) throw InvalidInput("GaussianProcess::fit: mismatched shapes");
  // Data-driven start: signal variance from the targets, length scales from the input spread.
  const Eigen::RowVectorXd y_mean = Y.colwise().mean();
  const double y_var = std::max((Y.rowwise() - y_mean).array().square().mean(), 1e-8);
  const Eigen::RowVectorXd x_var =
      (X.rowwise() - X.colwise().mean()).array().square().colwise().mean();
  Eigen::VectorXd p(3 + d);
  p[0] = std::log(y_var);
  p[1] = std::log(std::max(y_mean.squaredNorm() / Y.cols(), 1e-6));
  p[2] = std::log(10.0 / y_var);
  for (Eigen::Index k = 0; k < d; ++k) p[3 + k] = std::log(1.0 / std::max(d * x_var[k], 1e-4));
  const GpHyperparameterFit fit = fit_gp_hyperparameters(X, Y, p, options);
  GaussianProcess gp(std::move(X), std::move(Y), fit.h);
  if (stats) {
    stats->log_likelihood = fit.log_likelihood;
    stats->iterations = fit.iterations;
  }
  return gp;
}

GaussianProcess GaussianProcess::from_parts(Eigen::MatrixXd X, Eigen::MatrixXd Y,
                                            GpHyperparameters h, Eigen::MatrixXd L,
                                            Eigen::MatrixXd alpha) {
  const Eigen::Index n = X.rows();
  if (n < 1 || Y.rows() != n || h.w.size() != X.cols() || L.rows() != n || L.cols() != n ||
      alpha.rows() != n || alpha.cols() != Y.cols()) {
    throw InvalidInput("GaussianProcess: stored shapes do not match");
  }
  if (!(h.theta0 > 0) || !(h.theta1 >= 0) || !(h.beta > 0) || !(h.w.array() > 0).all() ||
      !(L.diagonal().array() > 0).all()) {
    throw InvalidInput("GaussianProcess: hyper-parameters and Cholesky diagonal must be positive");
  }
  GaussianProcess gp;
  gp.X_ = std::move(X);
  gp.Y_ = std::move(Y);
  gp.h_ = std::move(h);
  gp.L_ = std::move(L);
  gp.alpha_ = std::move(alpha);
  return gp;
}

void GaussianProcess::append(const Eigen::RowVectorXd& x, const Eigen::RowVectorXd& y) {
  const Eigen::Index n = X_.rows();
  if (x.size() != X_.cols() || y.size() != Y_.cols())
    throw InvalidInput("GaussianProcess::append: sample shape differs from the training data");
  const Eigen::VectorXd k = gp_kernel(X_, x, h_);
  const double k_new = gp_kernel(x, x, h_)(0, 0) + 1.0 / h_.beta;
  const Eigen::VectorXd u = L_.triangularView<Eigen::Lower>().solve(k);
  const double u2 = k_new - u.squaredNorm();
  if (!(u2 > 0)) throw SolverError("GaussianProcess::append: covariance not positive definite");
  L_.conservativeResize(n + 1, n + 1);
  L_.col(n).setZero();
  L_.row(n).head(n) = u.transpose();
  L_(n, n) = std::sqrt(u2);
  X_.conservativeResize(n + 1, Eigen::NoChange);
  X_.row(n) = x;
  Y_.conservativeResize(n + 1, Eigen::NoChange);
  Y_.row(n) = y;
  alpha_ = L_.triangularView<Eigen::Lower>().solve(Y_);
  L_.triangularView<Eigen::Lower>().transpose().solveInPlace(alpha_);
}

void GaussianProcess::predict(const Eigen::RowVectorXd& x, Eigen::RowVectorXd* mean,
                              double* variance) const {
  const Eigen::RowVectorXd k = gp_kernel(x, X_, h_);
  if (mean) *mean = k * alpha_;
  if (variance) {
    const Eigen::VectorXd v = L_.triangularView<Eigen::Lower>().solve(k.transpose());
    *variance = std::max(h_.theta0 + h_.theta1 - v.squaredNorm(), 0.0);
  }
}

}  // namespace morphkit
