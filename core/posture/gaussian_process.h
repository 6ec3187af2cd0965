// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include "core/posture/fit_gp_hyperparameters.h"
#include "core/posture/gp_kernel.h"

namespace morphkit {

struct GpFitStats {
  double log_likelihood = 0;  ///< eq. 5.6 at the fitted hyper-parameters
  int iterations = 0;
};

/// A Gaussian process regressor with the kernel of eq. 5.5, several output columns sharing one
/// covariance. Stores the training data, the lower Cholesky factor L of K (K = L L^T) and
/// alpha = K^-1 Y, so prediction (eqs. 5.8, 5.9) costs O(n d) for the mean and O(n^2) for the
/// variance.
class GaussianProcess {
public:
  GaussianProcess() = default;
  /// Factorises K for fixed hyper-parameters.
  /// @param X  n >= 1 by d inputs; Y  n by m targets; h.w of length d.
  /// @throws InvalidInput on mismatched shapes; SolverError if K is not positive definite.
  GaussianProcess(Eigen::MatrixXd X, Eigen::MatrixXd Y, GpHyperparameters h);

  /// Fits the hyper-parameters by maximising eq. 5.6 (fit_gp_hyperparameters(), one ARD weight
  /// per input, started from the targets' variance and the inputs' spread), then factorises.
  static GaussianProcess fit(Eigen::MatrixXd X, Eigen::MatrixXd Y, const GpFitOptions& options = {},
                             GpFitStats* stats = nullptr);

  /// A process exactly as stored (model files): no refactorisation, so writing it again gives
  /// the same numbers. @throws InvalidInput if a shape or a hyper-parameter is invalid.
  static GaussianProcess from_parts(Eigen::MatrixXd X, Eigen::MatrixXd Y, GpHyperparameters h,
                                    Eigen::MatrixXd L, Eigen::MatrixXd alpha);

  /// Appends one training sample (x: 1 by d, y: 1 by m) with the hyper-parameters unchanged,
  /// extending the Cholesky factor by one row in O(n^2) (thesis eqs. 5.15-5.17; L = U^T) and
  /// recomputing alpha by two triangular solves, O(n^2 m). Equals refactorising the n + 1 samples
  /// up to rounding. @throws InvalidInput on a shape mismatch; SolverError if K_new is not
  /// positive definite (u_*^2 <= 0).
  void append(const Eigen::RowVectorXd& x, const Eigen::RowVectorXd& y);

  /// Predictive mean (1 by m, eq. 5.8) and latent variance (eq. 5.9, without the noise 1/beta).
  void predict(const Eigen::RowVectorXd& x, Eigen::RowVectorXd* mean, double* variance) const;

  const Eigen::MatrixXd& inputs() const { return X_; }
  const Eigen::MatrixXd& targets() const { return Y_; }
  const GpHyperparameters& hyperparameters() const { return h_; }
  const Eigen::MatrixXd& cholesky() const { return L_; }   ///< n by n, lower triangular
  const Eigen::MatrixXd& alpha() const { return alpha_; }  ///< n by m

private:
  Eigen::MatrixXd X_, Y_, L_, alpha_;
  GpHyperparameters h_;
};

}  // namespace morphkit
