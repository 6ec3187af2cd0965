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

double LocalGpMixture::similarity(int q, const Eigen::RowVectorXd& x) const {
  const Eigen::RowVectorXd diff = x - regions_.at(q).centre;
  const Eigen::VectorXd& w = regions_[q].gp.hyperparameters().w;
  return std::exp(-0.5 * (diff.array().square() * w.transpose().array()).sum());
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
    return static_cast<int>(regions_.size()) - 1;
  }
  Region& region = regions_[best];
  if (max_samples > 0 && region.gp.inputs().rows() >= max_samples) return -1;
  region.gp.append(x, y);
  region.centre = region.gp.inputs().colwise().mean();
  return best;
}

void LocalGpMixture::predict(const Eigen::RowVectorXd& x, Eigen::RowVectorXd* mean,
                             double* variance) const {
  std::vector<double> d2;
  const std::vector<int> order = nearest_regions(x, &d2);
  const int l = static_cast<int>(order.size());
  // kRelativeDistance: eq. 5.10 with each local model's own W lets a model with long length
  // scales claim inputs far from its data; weighting by the predictive variance fails the same way
  // (such a model is confident everywhere). scripts/eval-posture.sh, spatial term only, eq. 5.23
  // error in cm on held-out seeds of walk / wave / turn: eq. 5.10 weights 9.34 / 5.23 / 15.12,
  // this rule 3.10 / 0.60 / 9.74.
  const double d_min = std::max(d2[order[0]], 1e-12);
  std::vector<double> w(l);
  double total = 0;
  for (int i = 0; i < l; ++i) {
    w[i] = weights_ == MixtureWeights::kSimilarity
               ? similarity(order[i], x)
               : std::exp(-4.0 * (d2[order[i]] - d_min) / d_min);
    total += w[i];
  }
  if (!(total > 0)) std::fill(w.begin(), w.end(), 1.0), total = l;
  Eigen::RowVectorXd mu = Eigen::RowVectorXd::Zero(regions_[0].gp.targets().cols());
  Eigen::RowVectorXd second = mu, m;
  double used = 0;
  for (int i = 0; i < l; ++i) {
    if (w[i] < 1e-9 * total) continue;  // no visible contribution: skip the O(S^2) prediction
    double v = 0;
    regions_[order[i]].gp.predict(x, &m, variance ? &v : nullptr);
    mu += w[i] * m;
    if (variance) second += w[i] * (m.array().square() + v).matrix();
    used += w[i];
  }
  total = used;
  mu /= total;
  if (mean) *mean = mu;
  if (variance) *variance = std::max((second / total - mu.array().square().matrix()).mean(), 0.0);
}

}  // namespace morphkit
