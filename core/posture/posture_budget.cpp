// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/posture_budget.h"

#include <cmath>
#include <limits>

namespace morphkit {

std::vector<int> posture_budget(const GaussianProcess& gp, double threshold) {
  const Eigen::Index n = gp.inputs().rows();
  const Eigen::MatrixXd& Y = gp.targets();
  const double noise = 1.0 / gp.hyperparameters().beta;
  const auto L = gp.cholesky().triangularView<Eigen::Lower>();
  Eigen::MatrixXd K_inv = L.transpose().solve(L.solve(Eigen::MatrixXd::Identity(n, n)));
  std::vector<int> kept(n);
  for (Eigen::Index i = 0; i < n; ++i) kept[i] = static_cast<int>(i);

  while (kept.size() > 1) {
    const Eigen::Index m = static_cast<Eigen::Index>(kept.size());
    Eigen::MatrixXd Yk(m, Y.cols());
    for (Eigen::Index i = 0; i < m; ++i) Yk.row(i) = Y.row(kept[i]);
    const Eigen::MatrixXd alpha = K_inv * Yk;
    double best = std::numeric_limits<double>::infinity();
    Eigen::Index drop = -1;
    for (Eigen::Index t = 0; t < m; ++t) {
      const double c = K_inv(t, t);
      // With all samples: latent variance noise - noise^2 c, plus the noise of y_t itself.
      const double var_full = std::max(2.0 * noise - noise * noise * c, 1e-300);
      const double var_loo = 1.0 / c;
      double kl = 0;
      for (Eigen::Index o = 0; o < Y.cols(); ++o) {
        const double diff = alpha(t, o) / c - noise * alpha(t, o);  // mu_full - mu_loo
        kl += 0.5 * std::log(var_loo / var_full) + (var_full + diff * diff) / (2.0 * var_loo) - 0.5;
      }
      if (kl < best) best = kl, drop = t;
    }
    if (!(best < threshold)) break;
    // Schur-complement downdate of K^-1 without row and column `drop`.
    Eigen::MatrixXd next(m - 1, m - 1);
    const double c = K_inv(drop, drop);
    for (Eigen::Index a = 0, ra = 0; a < m; ++a) {
      if (a == drop) continue;
      for (Eigen::Index b = 0, rb = 0; b < m; ++b) {
        if (b == drop) continue;
        next(ra, rb++) = K_inv(a, b) - K_inv(a, drop) * K_inv(drop, b) / c;
      }
      ++ra;
    }
    K_inv = std::move(next);
    kept.erase(kept.begin() + drop);
  }
  return kept;
}

}  // namespace morphkit
