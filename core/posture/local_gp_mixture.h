// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "core/posture/gaussian_process.h"

namespace morphkit {

struct LocalGpMixtureOptions {
  int regions = 30;        ///< Q, k-means regions (thesis 5.2.2: 30); 1 with samples 0 = full GP
  int samples = 50;        ///< S, samples per local GP at most (those nearest the centre); 0 = all
  int nearest = 3;         ///< L, local models combined per prediction (eq. 5.13)
  double budget_kl = 0;    ///< posture-budgeting KL threshold in nats (5.1.2); 0 keeps every sample
  std::uint64_t seed = 1;  ///< k-means++ seed
  GpFitOptions fit;        ///< per local model
};

struct LocalGpMixtureStats {
  int samples = 0;  ///< training samples given
  int used = 0;     ///< samples held by the local models after the S cap and budgeting
  int pruned = 0;   ///< samples removed by budgeting
  double mean_log_likelihood = 0;  ///< eq. 5.6 per local model, averaged
  int iterations = 0;              ///< L-BFGS-B iterations, summed
};

/// Local mixture of GPs for one joint (thesis 5.2.2, Algorithm 5.1): k-means into Q regions,
/// one GP per region with its own hyper-parameters; a prediction combines the L local models
/// whose centres are nearest (eqs. 5.12-5.13), weighted by closeness relative to the nearest
/// centre and by each model's confidence at x (local_gp_mixture.cpp says why not eq. 5.10).
class LocalGpMixture {
public:
  struct Region {
    Eigen::RowVectorXd centre;  ///< d, the k-means centre C_q
    GaussianProcess gp;
  };

  LocalGpMixture() = default;
  /// From stored regions (model files). @throws InvalidInput if empty, nearest < 1, or the input
  /// dimensions or output counts of the regions differ.
  LocalGpMixture(std::vector<Region> regions, int nearest);

  /// Trains on X (n by d features) and Y (n by m offsets).
  /// @param progress  optional, called with the fraction of regions done.
  /// @throws InvalidInput if n < Q or shapes differ; SolverError if a fit fails.
  static LocalGpMixture train(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y,
                              const LocalGpMixtureOptions& options,
                              LocalGpMixtureStats* stats = nullptr,
                              const std::function<void(double)>& progress = {});

  /// Weighted mean (1 by m) and variance (mixture variance averaged over the outputs).
  void predict(const Eigen::RowVectorXd& x, Eigen::RowVectorXd* mean, double* variance) const;

  const std::vector<Region>& regions() const { return regions_; }
  int nearest() const { return nearest_; }

private:
  std::vector<Region> regions_;
  int nearest_ = 3;
};

}  // namespace morphkit
