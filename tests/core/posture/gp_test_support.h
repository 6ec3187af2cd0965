// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Random inputs and the log-parameter vector of the GP tests.
#include <cmath>

#include "core/posture/gp_kernel.h"
#include "core/posture/random.h"

namespace morphkit::test {

inline Eigen::MatrixXd random_matrix(Random& r, int rows, int cols, double scale) {
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) M(i, j) = scale * r.normal();
  return M;
}

/// (log theta0, log theta1, log beta, log w_1 .. log w_d), the fit's parameters.
inline Eigen::VectorXd log_params(const GpHyperparameters& h) {
  Eigen::VectorXd p(3 + h.w.size());
  p << std::log(h.theta0), std::log(h.theta1), std::log(h.beta), h.w.array().log().matrix();
  return p;
}

inline GpHyperparameters from_log(const Eigen::VectorXd& p) {
  GpHyperparameters h;
  h.theta0 = std::exp(p[0]), h.theta1 = std::exp(p[1]), h.beta = std::exp(p[2]);
  h.w = p.tail(p.size() - 3).array().exp();
  return h;
}

}  // namespace morphkit::test
