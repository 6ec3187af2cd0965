// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "core/posture/gaussian_process.h"

namespace morphkit {

/// The ARD weights W of eq. 5.5 in each local model.
enum class KernelWeights {
  /// Default: one weight for every input dimension (W = w I), fitted with theta0, theta1, beta.
  /// A region holds 10-50 samples of a 9-18 dimensional feature; its own ARD weights then make a
  /// coordinate with little spread in the region decisive (length scales of 1 cm), which fits
  /// the region and fails on held-out motion (local_gp_mixture.cpp gives the measurements).
  kIsotropic,
  kArd,        ///< one weight per input dimension (eq. 5.5 as written)
  kLooChoice,  ///< per region, whichever of the two has the lower leave-one-out error
};

struct LocalGpMixtureOptions {
  int regions = 30;        ///< Q, k-means regions (thesis 5.2.2: 30); 1 with samples 0 = full GP
  int samples = 50;        ///< S, samples per local GP at most (those nearest the centre); 0 = all
  int nearest = 3;         ///< L, local models combined per prediction (eq. 5.13)
  double budget_kl = 0;    ///< posture-budgeting KL threshold in nats (5.1.2); 0 keeps every sample
  std::uint64_t seed = 1;  ///< k-means++ seed
  GpFitOptions fit;        ///< per local model
  KernelWeights kernel = KernelWeights::kIsotropic;
  /// Fit the hyper-parameters to the region's targets minus their mean (the constant prior mean
  /// of predict()); false fits the zero-mean GP of eq. 5.6 to the raw offsets.
  bool centre_targets = true;
  /// Robust fit of the local models (regions > 1): after a first fit, the samples whose
  /// leave-one-out residual exceeds this many LOO standard deviations are dropped and the region
  /// is fitted again once; 0 keeps every sample. A one-region (full) model keeps every sample,
  /// since the baselines of posture-correct use it as the store of all training samples.
  double outlier_z = 2.5;
};

/// How predict() weighs the L nearest local models.
enum class MixtureWeights {
  /// Default: exp(-4 (|x - C_l|^2 - d_min) / d_min), d_min the squared distance to the nearest
  /// centre: a Gaussian of the distance relative to the nearest one (local_gp_mixture.cpp says
  /// why not eq. 5.10 and gives the measurements).
  kRelativeDistance,
  /// Thesis eqs. 5.10-5.13: similarity(l) = exp(-1/2 (x - C_l)^T W_l (x - C_l)) with the ARD
  /// weights W_l of model l, normalised over the L models (uniform if every similarity is 0).
  kSimilarity,
};

struct LocalGpMixtureStats {
  int samples = 0;    ///< training samples given
  int used = 0;       ///< samples held by the local models after the S cap and budgeting
  int pruned = 0;     ///< samples removed by budgeting
  int outliers = 0;   ///< samples removed by the robust fit (outlier_z)
  int isotropic = 0;  ///< regions with the isotropic kernel
  double mean_log_likelihood = 0;  ///< eq. 5.6 per local model, averaged
  int iterations = 0;              ///< L-BFGS-B iterations, summed
};

/// Local mixture of GPs for one joint (thesis 5.2.2, Algorithm 5.1): k-means into Q regions,
/// one GP per region with its own hyper-parameters; a prediction combines the L local models
/// whose centres are nearest (eqs. 5.12-5.13), weighted by closeness relative to the nearest
/// centre by default, or by the similarity of eq. 5.10 (MixtureWeights). Each local GP has a
/// constant prior mean, the mean of its stored targets, so that an input far from a region's
/// samples predicts the region's mean offset, not the 0 of eq. 5.8.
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

  /// Weighted mean (1 by m) and variance (mixture variance of the latent offsets averaged over
  /// the outputs); `noise`, if given, gets the weighted mean of the models' noise variances
  /// 1/beta, so that variance + noise is the predictive variance of an observed offset.
  void predict(const Eigen::RowVectorXd& x, Eigen::RowVectorXd* mean, double* variance,
               double* noise = nullptr) const;

  /// How far `x` lies from the training data: the squared distance to the nearest stored input
  /// of the L nearest regions, over the typical squared distance between a stored input and its
  /// nearest neighbour in its region (the median over all regions' samples). About 1 or below
  /// inside the data; it grows with the square of the distance outside it. With `enough` > 0 the
  /// search stops at the first stored input within that novelty and returns its (then not
  /// necessarily the least) novelty, <= enough: for callers that only act above it.
  double novelty(const Eigen::RowVectorXd& x, double enough = 0) const;

  /// Eq. 5.10 for region q: exp(-1/2 (x - C_q)^T W_q (x - C_q)), W_q its GP's ARD weights.
  double similarity(int q, const Eigen::RowVectorXd& x) const;
  double log_similarity(int q, const Eigen::RowVectorXd& x) const;  ///< log of similarity()

  /// Incremental learning, thesis Algorithm 5.2: among the L nearest regions, the one with the
  /// highest similarity (eq. 5.10) gets (x, y) appended (GaussianProcess::append, O(S^2)) and its
  /// centre becomes the mean of its inputs; if every similarity is at most `new_region_below`, a
  /// new one-sample region centred at x starts, with the hyper-parameters of the most similar.
  /// A region already holding `max_samples` samples (> 0) takes no more: nothing happens.
  /// @return the region that changed (regions().size() - 1 for a new one), or -1 for none.
  int append(const Eigen::RowVectorXd& x, const Eigen::RowVectorXd& y, double new_region_below,
             int max_samples);

  void set_nearest(int nearest);  ///< @throws InvalidInput if nearest < 1
  void set_weights(MixtureWeights weights) { weights_ = weights; }

  const std::vector<Region>& regions() const { return regions_; }
  int nearest() const { return nearest_; }
  MixtureWeights weights() const { return weights_; }

private:
  std::vector<int> nearest_regions(const Eigen::RowVectorXd& x, std::vector<double>* d2) const;
  void refresh(std::size_t q);  ///< recomputes mean_[q] and ones_[q] from regions_[q]
  void predict_region(std::size_t q, const Eigen::RowVectorXd& x, Eigen::RowVectorXd* mean,
                      double* variance) const;

  std::vector<Region> regions_;
  std::vector<Eigen::RowVectorXd> mean_;  ///< per region: the mean of its targets, 1 by m
  std::vector<Eigen::VectorXd> ones_;     ///< per region: K^-1 1, n by 1
  /// per region: each stored input's squared distance to its nearest neighbour in the region
  std::vector<std::vector<double>> spacing_;
  double typical_spacing_ = 0;  ///< the median of all spacing_ entries (novelty()'s unit)
  int nearest_ = 3;
  MixtureWeights weights_ = MixtureWeights::kRelativeDistance;
};

}  // namespace morphkit
