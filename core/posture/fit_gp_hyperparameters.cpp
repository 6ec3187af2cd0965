// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/fit_gp_hyperparameters.h"

#include <LBFGSB.h>

#include <cmath>
#include <exception>
#include <limits>

#include "core/errors.h"
#include "core/posture/gp_log_marginal_likelihood.h"
#include "core/posture/scoped_fp_traps_off.h"

namespace morphkit {

GpHyperparameterFit fit_gp_hyperparameters(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y,
                                           const Eigen::VectorXd& start,
                                           const GpFitOptions& options) {
  const Eigen::Index n = X.rows(), d = X.cols(), k = start.size() - 3;
  if (n < 1 || Y.rows() != n) throw InvalidInput("fit_gp_hyperparameters: mismatched shapes");
  if (k != d && k != 1) {
    throw InvalidInput("fit_gp_hyperparameters: start needs 3 + d or 4 log parameters");
  }
  const bool shared = k != d;  // one weight for every input dimension
  const auto hyper = [&](const Eigen::VectorXd& p) {
    GpHyperparameters h;
    h.theta0 = std::exp(p[0]);
    h.theta1 = std::exp(p[1]);
    h.beta = std::exp(p[2]);
    if (shared) {
      h.w = Eigen::VectorXd::Constant(d, std::exp(p[3]));
    } else {
      h.w = p.tail(d).array().exp();
    }
    return h;
  };
  Eigen::VectorXd lb(3 + k), ub(3 + k);
  lb << std::log(1e-10), std::log(1e-10), std::log(1.0),
      Eigen::VectorXd::Constant(k, std::log(1e-4));
  ub << std::log(10.0), std::log(10.0), std::log(1e8), Eigen::VectorXd::Constant(k, std::log(1e6));
  Eigen::VectorXd p = start.cwiseMax(lb).cwiseMin(ub);

  // -LML and its gradient for the minimiser; remembers the best point, because a failed line
  // search (LBFGSpp throws) must still leave us with the best parameters seen.
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_p;
  auto objective = [&](const Eigen::VectorXd& q, Eigen::VectorXd& grad) {
    try {
      Eigen::VectorXd g;
      const double lml = gp_log_marginal_likelihood(X, Y, hyper(q), &g);
      if (!std::isfinite(lml) || !g.allFinite()) throw SolverError("non-finite likelihood");
      if (shared) {
        grad.resize(4);
        grad << -g[0], -g[1], -g[2], -g.tail(d).sum();
      } else {
        grad = -g;
      }
      if (-lml < best) best = -lml, best_p = q;
      return -lml;
    } catch (const SolverError&) {
      grad.setZero(q.size());
      return std::numeric_limits<double>::max() / 4;
    }
  };
  LBFGSpp::LBFGSBParam<double> param;
  param.max_iterations = options.max_iterations;
  param.epsilon = options.epsilon;
  param.max_linesearch = 30;
  LBFGSpp::LBFGSBSolver<double> solver(param);
  double fx = 0;
  GpHyperparameterFit fit;
  fit.iterations = options.max_iterations;
  try {
    const ScopedFpTrapsOff no_traps;  // LBFGSpp's line search may divide by zero (see there)
    fit.iterations = solver.minimize(objective, p, fx, lb, ub);
  } catch (const std::exception&) {
    // the line search gave up: keep the best point seen
  }
  if (best_p.size() == 0) throw SolverError("GP fit: no valid hyper-parameters found");
  fit.h = hyper(best_p);
  fit.log_likelihood = -best;
  return fit;
}

}  // namespace morphkit
