// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/local_gp_mixture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "core/errors.h"
#include "core/posture/fit_gp_hyperparameters.h"
#include "core/posture/gp_kernel.h"
#include "core/posture/kmeans.h"
#include "core/posture/posture_budget.h"

namespace morphkit {

LocalGpMixture::LocalGpMixture(std::vector<Region> regions, int nearest)
    : regions_(std::move(regions)), nearest_(nearest) {
  if (regions_.empty() || nearest_ < 1) {
    throw InvalidInput("LocalGpMixture: needs at least one region and nearest >= 1");
  }
  const Eigen::Index d = regions_[0].centre.size(), m = regions_[0].gp.targets().cols();
  for (const Region& r : regions_) {
    if (r.centre.size() != d || r.gp.inputs().cols() != d || r.gp.targets().cols() != m) {
      throw InvalidInput("LocalGpMixture: regions differ in input or output dimension");
    }
  }
  for (std::size_t q = 0; q < regions_.size(); ++q) refresh(q);
}

void LocalGpMixture::refresh(std::size_t q) {
  mean_.resize(regions_.size());
  ones_.resize(regions_.size());
  const GaussianProcess& gp = regions_[q].gp;
  mean_[q] = gp.targets().colwise().mean();
  const auto L = gp.cholesky().triangularView<Eigen::Lower>();
  ones_[q] = L.solve(Eigen::VectorXd::Ones(gp.inputs().rows()));
  L.transpose().solveInPlace(ones_[q]);
  spacing_.resize(regions_.size());
  const Eigen::MatrixXd& X = gp.inputs();
  std::vector<double>& spacing = spacing_[q];
  spacing.assign(X.rows() > 1 ? X.rows() : 0, std::numeric_limits<double>::infinity());
  for (Eigen::Index i = 0; i < X.rows() && X.rows() > 1; ++i) {
    for (Eigen::Index k = i + 1; k < X.rows(); ++k) {
      const double d = (X.row(i) - X.row(k)).squaredNorm();
      spacing[i] = std::min(spacing[i], d);
      spacing[k] = std::min(spacing[k], d);
    }
  }
  std::vector<double> all;
  for (const std::vector<double>& r : spacing_) all.insert(all.end(), r.begin(), r.end());
  if (!all.empty()) {
    std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
    typical_spacing_ = all[all.size() / 2];
  }
}

double LocalGpMixture::novelty(const Eigen::RowVectorXd& x, double enough) const {
  const double unit = std::max(typical_spacing_, 1e-12), stop = enough * unit;
  std::vector<double> d2;
  double nearest = std::numeric_limits<double>::infinity();
  for (int q : nearest_regions(x, &d2)) {  // nearest centre first: inside the data, stops soon
    const Eigen::MatrixXd& X = regions_[q].gp.inputs();
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      nearest = std::min(nearest, (X.row(i) - x).squaredNorm());
      if (nearest <= stop) return std::min(nearest / unit, enough);
    }
  }
  return nearest / unit;
}

// A GP with the constant prior mean m (the region's mean target): m + k^T K^-1 (Y - 1 m)
// = k^T alpha + m (1 - k^T K^-1 1), with alpha = K^-1 Y as stored; the variance is eq. 5.9.
void LocalGpMixture::predict_region(std::size_t q, const Eigen::RowVectorXd& x,
                                    Eigen::RowVectorXd* mean, double* variance) const {
  const GaussianProcess& gp = regions_[q].gp;
  const Eigen::RowVectorXd k = gp_kernel(x, gp.inputs(), gp.hyperparameters());
  *mean = k * gp.alpha() + (1.0 - k.dot(ones_[q].transpose())) * mean_[q];
  if (variance) {
    const Eigen::VectorXd v = gp.cholesky().triangularView<Eigen::Lower>().solve(k.transpose());
    const GpHyperparameters& h = gp.hyperparameters();
    *variance = std::max(h.theta0 + h.theta1 - v.squaredNorm(), 0.0);
  }
}

namespace {

// Fits the hyper-parameters to the targets minus their mean (the constant prior mean that
// predict() uses), then factorises with the targets as given, so that the stored process (and
// the model file) keeps the raw offsets and alpha = K^-1 Y.
GaussianProcess fit_ard(const Eigen::MatrixXd& Xq, const Eigen::MatrixXd& Yq,
                        const LocalGpMixtureOptions& options, GpFitStats* fit) {
  if (!options.centre_targets) return GaussianProcess::fit(Xq, Yq, options.fit, fit);
  const Eigen::MatrixXd centred = Yq.rowwise() - Yq.colwise().mean();
  const GaussianProcess g = GaussianProcess::fit(Xq, centred, options.fit, fit);
  return GaussianProcess(Xq, Yq, g.hyperparameters());
}

// Leave-one-out residuals in closed form (K^-1 of the noisy covariance; Rasmussen and Williams
// eq. 5.12): r_i = [K^-1 (Y - mean)]_i / [K^-1]_ii, variance 1 / [K^-1]_ii. A sample whose
// residual is more than z LOO standard deviations (root mean square over the outputs) is one the
// rest of its region contradicts.
std::vector<int> loo_inliers(const GaussianProcess& gp, double z) {
  const Eigen::Index n = gp.inputs().rows();
  const auto L = gp.cholesky().triangularView<Eigen::Lower>();
  Eigen::MatrixXd Kinv = L.solve(Eigen::MatrixXd::Identity(n, n));
  L.transpose().solveInPlace(Kinv);
  const Eigen::MatrixXd centred = gp.targets().rowwise() - gp.targets().colwise().mean();
  const Eigen::MatrixXd a = Kinv * centred;
  std::vector<int> kept;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double z2 = a.row(i).squaredNorm() / Kinv(i, i) / a.cols();  // r^2 / var, per output
    if (z2 <= z * z) kept.push_back(static_cast<int>(i));
  }
  if (kept.empty()) kept.push_back(0);
  return kept;
}

// Eq. 5.5 with one length scale for every input dimension (W = w I): theta0, theta1, beta, w
// fitted by fit_gp_hyperparameters().
// Why (scripts/eval-posture.sh data, spatial term only, eq. 5.23 error in cm on held-out seeds,
// mean of walk 2/3, wave 2/3, turn 2/3): ARD per region 4.46 (kNN, k = 5, on the same samples
// 4.14); ARD with centred targets and the robust fit 4.30; per region the lower-LOO of ARD and
// isotropic 4.21; isotropic everywhere 4.06, with the robust fit 3.98. A region's own LOO error
// prefers ARD: it fits the region, and the held-out motion is what it gets wrong. One ARD set
// per joint shared by every region (fitted on 300 samples) was worse still: 4.74.
GaussianProcess fit_isotropic(const Eigen::MatrixXd& Xq, const Eigen::MatrixXd& Yq,
                              const LocalGpMixtureOptions& options, GpFitStats* stats) {
  const Eigen::Index d = Xq.cols();
  const Eigen::MatrixXd Yc =
      options.centre_targets ? Eigen::MatrixXd(Yq.rowwise() - Yq.colwise().mean()) : Yq;
  const double y_var = std::max(Yc.array().square().mean(), 1e-8);
  const double x_var = std::max((Xq.rowwise() - Xq.colwise().mean()).array().square().mean(), 1e-8);
  Eigen::VectorXd p(4);
  p << std::log(y_var), std::log(1e-6), std::log(10.0 / y_var), std::log(1.0 / (d * x_var));
  const GpHyperparameterFit fit = fit_gp_hyperparameters(Xq, Yc, p, options.fit);
  if (stats) stats->log_likelihood = fit.log_likelihood, stats->iterations = fit.iterations;
  return GaussianProcess(Xq, Yq, fit.h);
}

// Mean squared leave-one-out residual of the offsets about their mean (closed form, as above).
double loo_error(const GaussianProcess& gp) {
  const Eigen::Index n = gp.inputs().rows();
  const auto L = gp.cholesky().triangularView<Eigen::Lower>();
  Eigen::MatrixXd Kinv = L.solve(Eigen::MatrixXd::Identity(n, n));
  L.transpose().solveInPlace(Kinv);
  const Eigen::MatrixXd a = Kinv * (gp.targets().rowwise() - gp.targets().colwise().mean());
  double e = 0;
  for (Eigen::Index i = 0; i < n; ++i) e += a.row(i).squaredNorm() / (Kinv(i, i) * Kinv(i, i));
  return e / n;
}

// The kernel of options.kernel; counts isotropic regions in *isotropic.
GaussianProcess fit_region(const Eigen::MatrixXd& Xq, const Eigen::MatrixXd& Yq,
                           const LocalGpMixtureOptions& options, GpFitStats* fit, int* isotropic) {
  if (options.kernel == KernelWeights::kArd) return fit_ard(Xq, Yq, options, fit);
  GaussianProcess g = fit_isotropic(Xq, Yq, options, fit);
  if (options.kernel == KernelWeights::kLooChoice) {
    GpFitStats ard_fit;
    GaussianProcess a = fit_ard(Xq, Yq, options, &ard_fit);
    if (loo_error(a) < loo_error(g)) {
      if (fit) *fit = ard_fit;
      return a;
    }
  }
  ++*isotropic;
  return g;
}

}  // namespace

LocalGpMixture LocalGpMixture::train(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y,
                                     const LocalGpMixtureOptions& options,
                                     LocalGpMixtureStats* stats,
                                     const std::function<void(double)>& progress) {
  const Eigen::Index n = X.rows();
  if (Y.rows() != n) throw InvalidInput("LocalGpMixture: inputs and targets differ in count");
  if (options.regions < 1 || n < options.regions) {
    throw InvalidInput("the model needs at least " + std::to_string(options.regions) +
                       " samples per joint (one per region), got " + std::to_string(n));
  }
  KMeansOptions km;
  km.seed = options.seed;
  const KMeansResult clusters = options.regions == 1
                                    ? KMeansResult{X.colwise().mean(), std::vector<int>(n, 0), 0}
                                    : kmeans(X, options.regions, km);
  std::vector<std::vector<int>> members(options.regions);
  for (Eigen::Index i = 0; i < n; ++i) members[clusters.labels[i]].push_back(static_cast<int>(i));

  LocalGpMixtureStats s;
  s.samples = static_cast<int>(n);
  std::vector<Region> regions;
  for (int q = 0; q < options.regions; ++q) {
    std::vector<int>& idx = members[q];
    const Eigen::RowVectorXd centre = clusters.centres.row(q);
    // The S samples nearest the centre represent the region best; ties keep index order.
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
      return (X.row(a) - centre).squaredNorm() < (X.row(b) - centre).squaredNorm();
    });
    if (options.samples > 0 && static_cast<int>(idx.size()) > options.samples)
      idx.resize(options.samples);
    Eigen::MatrixXd Xq(idx.size(), X.cols()), Yq(idx.size(), Y.cols());
    for (std::size_t i = 0; i < idx.size(); ++i)
      Xq.row(i) = X.row(idx[i]), Yq.row(i) = Y.row(idx[i]);
    GpFitStats fit;
    int isotropic = 0;
    GaussianProcess gp = fit_region(Xq, Yq, options, &fit, &isotropic);
    if (options.outlier_z > 0 && options.regions > 1 && Xq.rows() > 3) {
      const std::vector<int> kept = loo_inliers(gp, options.outlier_z);
      if (kept.size() < static_cast<std::size_t>(Xq.rows())) {
        s.outliers += static_cast<int>(Xq.rows() - kept.size());
        Eigen::MatrixXd Xk(kept.size(), X.cols()), Yk(kept.size(), Y.cols());
        for (std::size_t i = 0; i < kept.size(); ++i)
          Xk.row(i) = Xq.row(kept[i]), Yk.row(i) = Yq.row(kept[i]);
        Xq = std::move(Xk), Yq = std::move(Yk);
        isotropic = 0;
        gp = fit_region(Xq, Yq, options, &fit, &isotropic);
      }
    }
    if (options.budget_kl > 0) {
      const std::vector<int> kept = posture_budget(gp, options.budget_kl);
      s.pruned += static_cast<int>(idx.size() - kept.size());
      if (kept.size() < idx.size()) {
        Eigen::MatrixXd Xk(kept.size(), X.cols()), Yk(kept.size(), Y.cols());
        for (std::size_t i = 0; i < kept.size(); ++i)
          Xk.row(i) = Xq.row(kept[i]), Yk.row(i) = Yq.row(kept[i]);
        gp = GaussianProcess(std::move(Xk), std::move(Yk), gp.hyperparameters());
      }
    }
    s.isotropic += isotropic;
    s.used += static_cast<int>(gp.inputs().rows());
    s.mean_log_likelihood += fit.log_likelihood / options.regions;
    s.iterations += fit.iterations;
    regions.push_back(Region{centre, std::move(gp)});
    if (progress) progress(static_cast<double>(q + 1) / options.regions);
  }
  if (stats) *stats = s;
  return LocalGpMixture(std::move(regions), options.nearest);
}

std::vector<int> LocalGpMixture::nearest_regions(const Eigen::RowVectorXd& x,
                                                 std::vector<double>* d2) const {
  const int q = static_cast<int>(regions_.size());
  const int l = std::min(nearest_, q);
  std::vector<double>& d = *d2;
  d.resize(q);
  for (int r = 0; r < q; ++r) d[r] = (x - regions_[r].centre).squaredNorm();
  std::vector<int> order(q);
  std::iota(order.begin(), order.end(), 0);
  std::partial_sort(order.begin(), order.begin() + l, order.end(),
                    [&](int a, int b) { return d[a] < d[b] || (d[a] == d[b] && a < b); });
  order.resize(l);
  return order;
}

double LocalGpMixture::log_similarity(int q, const Eigen::RowVectorXd& x) const {
  const Eigen::RowVectorXd diff = x - regions_.at(q).centre;
  const Eigen::VectorXd& w = regions_[q].gp.hyperparameters().w;
  return -0.5 * (diff.array().square() * w.transpose().array()).sum();
}

double LocalGpMixture::similarity(int q, const Eigen::RowVectorXd& x) const {
  return std::exp(log_similarity(q, x));
}

void LocalGpMixture::set_nearest(int nearest) {
  if (nearest < 1) throw InvalidInput("LocalGpMixture: nearest must be at least 1");
  nearest_ = nearest;
}

int LocalGpMixture::append(const Eigen::RowVectorXd& x, const Eigen::RowVectorXd& y,
                           double new_region_below, int max_samples) {
  std::vector<double> d2;
  const std::vector<int> order = nearest_regions(x, &d2);
  int best = order[0];
  double best_similarity = -1;
  for (int r : order) {
    const double s = similarity(r, x);
    if (s > best_similarity) best_similarity = s, best = r;
  }
  if (best_similarity <= new_region_below) {
    GaussianProcess gp(x, y, regions_[best].gp.hyperparameters());
    regions_.push_back(Region{x, std::move(gp)});
    refresh(regions_.size() - 1);
    return static_cast<int>(regions_.size()) - 1;
  }
  Region& region = regions_[best];
  if (max_samples > 0 && region.gp.inputs().rows() >= max_samples) return -1;
  region.gp.append(x, y);
  region.centre = region.gp.inputs().colwise().mean();
  refresh(best);
  return best;
}

void LocalGpMixture::predict(const Eigen::RowVectorXd& x, Eigen::RowVectorXd* mean,
                             double* variance, double* noise) const {
  std::vector<double> d2;
  const std::vector<int> order = nearest_regions(x, &d2);
  const int l = static_cast<int>(order.size());
  // kRelativeDistance: eq. 5.10 with each local model's own W lets a model with long length
  // scales claim inputs far from its data; weighting by the predictive variance fails the same way
  // (such a model is confident everywhere). scripts/eval-posture.sh, spatial term only, eq. 5.23
  // error in cm on held-out seeds of walk / wave / turn: eq. 5.10 weights 9.34 / 5.23 / 15.12,
  // this rule 3.10 / 0.60 / 9.74 (ARD kernels); with the isotropic kernels 10.98 / 9.10 / 14.88
  // against 2.12 / 0.40 / 9.23.
  const double d_min = std::max(d2[order[0]], 1e-12);
  std::vector<double> w(l);
  double total = 0;
  if (weights_ == MixtureWeights::kSimilarity) {
    // Eq. 5.10 normalised over the L models (eqs. 5.11-5.12) in the log domain: the same ratios,
    // without every similarity underflowing to 0 (then the weights would be uniform) when x is
    // several length scales from every centre.
    double top = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < l; ++i) top = std::max(top, w[i] = log_similarity(order[i], x));
    for (int i = 0; i < l; ++i) total += w[i] = std::exp(w[i] - top);
  } else {
    for (int i = 0; i < l; ++i) total += w[i] = std::exp(-4.0 * (d2[order[i]] - d_min) / d_min);
  }
  if (!(total > 0)) std::fill(w.begin(), w.end(), 1.0), total = l;
  Eigen::RowVectorXd mu = Eigen::RowVectorXd::Zero(regions_[0].gp.targets().cols());
  Eigen::RowVectorXd second = mu, m;
  double used = 0, noise_sum = 0;
  for (int i = 0; i < l; ++i) {
    if (w[i] < 1e-9 * total) continue;  // no visible contribution: skip the O(S^2) prediction
    double v = 0;
    predict_region(order[i], x, &m, variance ? &v : nullptr);
    mu += w[i] * m;
    noise_sum += w[i] / regions_[order[i]].gp.hyperparameters().beta;
    if (variance) second += w[i] * (m.array().square() + v).matrix();
    used += w[i];
  }
  total = used;
  mu /= total;
  if (mean) *mean = mu;
  if (noise) *noise = noise_sum / total;
  if (variance) *variance = std::max((second / total - mu.array().square().matrix()).mean(), 0.0);
}

}  // namespace morphkit
