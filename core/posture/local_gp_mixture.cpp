// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/local_gp_mixture.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/errors.h"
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
}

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
    GaussianProcess gp = GaussianProcess::fit(Xq, Yq, options.fit, &fit);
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
    s.used += static_cast<int>(gp.inputs().rows());
    s.mean_log_likelihood += fit.log_likelihood / options.regions;
    s.iterations += fit.iterations;
    regions.push_back(Region{centre, std::move(gp)});
    if (progress) progress(static_cast<double>(q + 1) / options.regions);
  }
  if (stats) *stats = s;
  return LocalGpMixture(std::move(regions), options.nearest);
}

void LocalGpMixture::predict(const Eigen::RowVectorXd& x, Eigen::RowVectorXd* mean,
                             double* variance) const {
  const int q = static_cast<int>(regions_.size());
  const int l = std::min(nearest_, q);
  std::vector<double> d2(q);
  for (int r = 0; r < q; ++r) d2[r] = (x - regions_[r].centre).squaredNorm();
  std::vector<int> order(q);
  std::iota(order.begin(), order.end(), 0);
  std::partial_sort(order.begin(), order.begin() + l, order.end(),
                    [&](int a, int b) { return d2[a] < d2[b] || (d2[a] == d2[b] && a < b); });
  // Weights: eq. 5.10 with each local model's own W let a model with long length scales claim
  // inputs far from its data (eq. 5.23 error on unseen simulated pairs 0.112 m against 0.060 m
  // for this rule, tests/core/posture/train_posture_model_test.cpp). Instead: a Gaussian of the
  // squared distance relative to that of the nearest centre, times the local model's confidence
  // (prior variance over predictive variance), so a model only counts where it has data.
  const double d_min = std::max(d2[order[0]], 1e-12);
  Eigen::RowVectorXd mu = Eigen::RowVectorXd::Zero(regions_[0].gp.targets().cols());
  Eigen::RowVectorXd second = mu;
  double total = 0;
  for (int i = 0; i < l; ++i) {
    Eigen::RowVectorXd m;
    double v = 0;
    const GaussianProcess& gp = regions_[order[i]].gp;
    gp.predict(x, &m, &v);
    const double w =
        std::exp(-2.0 * (d2[order[i]] - d_min) / d_min) / (v / gp.hyperparameters().theta0 + 1e-3);
    mu += w * m;
    second += w * (m.array().square() + v).matrix();
    total += w;
  }
  mu /= total;
  if (mean) *mean = mu;
  if (variance) *variance = std::max((second / total - mu.array().square().matrix()).mean(), 0.0);
}

}  // namespace morphkit
