// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/warp/mls_warp.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "core/errors.h"

namespace morphkit {

MlsWarp::MlsWarp(Points2 p, Points2 q, MlsOptions options)
    : p_(std::move(p)), q_(std::move(q)), options_(options) {
  const Eigen::Index n = p_.rows();
  if (n != q_.rows()) {
    throw InvalidInput("control points: " + std::to_string(n) + " source and " +
                       std::to_string(q_.rows()) + " target points (counts must match)");
  }
  const bool affine = options_.variant == MlsVariant::affine;
  const Eigen::Index need = affine ? 3 : 2;
  if (n < need) {
    throw InvalidInput("control points: " + std::to_string(n) + " given, the " +
                       (affine ? "affine" : "similarity and rigid") + " variant needs at least " +
                       std::to_string(need));
  }
  if (!p_.allFinite() || !q_.allFinite()) throw InvalidInput("control points: non-finite value");
  if (!(options_.alpha > 0) || !std::isfinite(options_.alpha)) {
    throw InvalidInput("control points: alpha must be > 0");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      if ((p_.row(i) - p_.row(j)).norm() < 1e-9) {
        throw InvalidInput("control points " + std::to_string(i) + " and " + std::to_string(j) +
                           " coincide");
      }
    }
  }
  if (affine) {
    const Eigen::RowVector2d mean = p_.colwise().mean();
    const Points2 c = p_.rowwise() - mean;
    const Eigen::Matrix2d cov = c.transpose() * c;
    if (std::abs(cov.determinant()) <= 1e-12 * cov.squaredNorm()) {
      throw InvalidInput("control points: all on one line (the affine variant needs a triangle)");
    }
  }
}

Eigen::Vector2d MlsWarp::map(const Eigen::Vector2d& v) const {
  const Eigen::Index n = p_.rows();
  // Eq. 4.7 weights and the weighted centroids p*, q*.
  double w_sum = 0;
  Eigen::Vector2d ps = Eigen::Vector2d::Zero(), qs = Eigen::Vector2d::Zero();
  constexpr int kStack = 64;
  double w_stack[kStack];
  std::vector<double> w_heap(n > kStack ? static_cast<std::size_t>(n) : 0);
  double* w = n > kStack ? w_heap.data() : w_stack;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d2 = (p_.row(i).transpose() - v).squaredNorm();
    if (d2 < 1e-24) return q_.row(i).transpose();
    w[i] = options_.alpha == 1 ? 1 / d2 : std::pow(d2, -options_.alpha);
    w_sum += w[i];
    ps += w[i] * p_.row(i).transpose(), qs += w[i] * q_.row(i).transpose();
  }
  ps /= w_sum, qs /= w_sum;
  const Eigen::Vector2d x = v - ps;
  if (options_.variant == MlsVariant::affine) {
    // Eq. 4.6: M = (sum w p^T p)^-1 sum w p^T q (row vectors p^, q^).
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero(), B = Eigen::Matrix2d::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector2d a = p_.row(i).transpose() - ps, b = q_.row(i).transpose() - qs;
      A += w[i] * a * a.transpose(), B += w[i] * a * b.transpose();
    }
    const double det = A.determinant();
    if (std::abs(det) > 1e-12 * A.squaredNorm()) {
      return (x.transpose() * A.inverse() * B).transpose() + qs;
    }
    // The controls of this frame lie on one line: fall through to the similarity fit.
  }
  // Eqs. 4.8-4.9 in complex numbers: the best similarity is z -> m z with
  // m = sum w conj(p^) q^ / sum w |p^|^2; the rigid variant uses m / |m|.
  double re = 0, im = 0, mu = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double ax = p_(i, 0) - ps.x(), ay = p_(i, 1) - ps.y();
    const double bx = q_(i, 0) - qs.x(), by = q_(i, 1) - qs.y();
    re += w[i] * (ax * bx + ay * by), im += w[i] * (ax * by - ay * bx);
    mu += w[i] * (ax * ax + ay * ay);
  }
  double mr = 1, mi = 0;
  if (options_.variant == MlsVariant::rigid) {
    const double len = std::hypot(re, im);
    if (len > 0) mr = re / len, mi = im / len;
  } else if (mu > 0) {
    mr = re / mu, mi = im / mu;
  }
  return {mr * x.x() - mi * x.y() + qs.x(), mi * x.x() + mr * x.y() + qs.y()};
}

}  // namespace morphkit
