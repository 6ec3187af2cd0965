// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/kmeans.h"

#include <limits>
#include <string>

#include "core/errors.h"
#include "core/posture/random.h"

namespace morphkit {
namespace {

int nearest(const Eigen::MatrixXd& C, const Eigen::RowVectorXd& x, double* squared) {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < C.rows(); ++c) {
    const double d = (C.row(c) - x).squaredNorm();
    if (d < best_d) best_d = d, best = static_cast<int>(c);
  }
  if (squared) *squared = best_d;
  return best;
}

}  // namespace

KMeansResult kmeans(const Eigen::MatrixXd& X, int k, const KMeansOptions& options) {
  const Eigen::Index n = X.rows();
  if (k < 1 || n < k) {
    throw InvalidInput("k-means needs at least " + std::to_string(k) + " samples, got " +
                       std::to_string(n));
  }
  Random random(options.seed);
  KMeansResult r;
  r.centres.resize(k, X.cols());
  r.centres.row(0) =
      X.row(static_cast<Eigen::Index>(random.next() % static_cast<std::uint64_t>(n)));
  Eigen::VectorXd d2(n);
  for (Eigen::Index i = 0; i < n; ++i) d2[i] = (X.row(i) - r.centres.row(0)).squaredNorm();
  for (int c = 1; c < k; ++c) {
    const double total = d2.sum();
    Eigen::Index pick = 0;
    if (total > 0) {
      double u = random.uniform() * total;
      for (pick = 0; pick + 1 < n && u >= d2[pick]; ++pick) u -= d2[pick];
    } else {
      pick = static_cast<Eigen::Index>(random.next() % static_cast<std::uint64_t>(n));
    }
    r.centres.row(c) = X.row(pick);
    for (Eigen::Index i = 0; i < n; ++i)
      d2[i] = std::min(d2[i], (X.row(i) - r.centres.row(c)).squaredNorm());
  }

  r.labels.assign(n, -1);
  for (r.iterations = 0; r.iterations < options.max_iterations; ++r.iterations) {
    bool changed = false;
    Eigen::VectorXd dist(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const int c = nearest(r.centres, X.row(i), &dist[i]);
      if (c != r.labels[i]) r.labels[i] = c, changed = true;
    }
    if (!changed) break;
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(k, X.cols());
    Eigen::VectorXi count = Eigen::VectorXi::Zero(k);
    for (Eigen::Index i = 0; i < n; ++i) sum.row(r.labels[i]) += X.row(i), ++count[r.labels[i]];
    for (int c = 0; c < k; ++c) {
      if (count[c] > 0) {
        r.centres.row(c) = sum.row(c) / count[c];
        continue;
      }
      Eigen::Index far = 0;
      dist.maxCoeff(&far);
      r.centres.row(c) = X.row(far);
      dist[far] = 0;
      --count[r.labels[far]];
      r.labels[far] = c;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) r.labels[i] = nearest(r.centres, X.row(i), nullptr);
  // A final relabelling can empty a cluster again only with exactly tied samples; give it one.
  std::vector<int> count(k, 0);
  for (int l : r.labels) ++count[l];
  for (int c = 0; c < k; ++c) {
    if (count[c] > 0) continue;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (count[r.labels[i]] > 1) {
        --count[r.labels[i]], r.labels[i] = c, ++count[c];
        r.centres.row(c) = X.row(i);
        break;
      }
    }
  }
  return r;
}

}  // namespace morphkit
