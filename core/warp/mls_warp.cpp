// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/warp/mls_warp.h"

#include <Eigen/Dense>
#include <algorithm>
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

MlsPrecomputed::MlsPrecomputed(Points2 p, Points2 nodes, MlsOptions options, std::size_t max_values)
    : p_(std::move(p)), nodes_(std::move(nodes)), options_(options) {
  MlsWarp(p_, p_, options_);  // validates p and the options
  if (!nodes_.allFinite()) throw InvalidInput("MLS nodes: non-finite value");
  const std::size_t n = static_cast<std::size_t>(p_.rows());
  const std::size_t per_node = static_cast<std::size_t>(per_control()) * n;
  const std::size_t count = static_cast<std::size_t>(nodes_.rows());
  if (count == 0 || per_node * count > max_values) return;
  coef_.resize(per_node * count);
  extra_.resize(3 * count);
  for (std::size_t k = 0; k < count; ++k) {
    coefficients(nodes_.row(static_cast<Eigen::Index>(k)).transpose(), &coef_[k * per_node],
                 &extra_[3 * k]);
  }
  stored_ = true;
}

int MlsPrecomputed::per_control() const {
  return options_.variant == MlsVariant::affine       ? 1
         : options_.variant == MlsVariant::similarity ? 2
                                                      : 3;
}

void MlsPrecomputed::coefficients(const Eigen::Vector2d& v, double* coef, double* extra) const {
  const Eigen::Index n = p_.rows();
  const int k = per_control();
  std::fill(coef, coef + k * n, 0.0);
  extra[0] = extra[1] = extra[2] = 0;
  // Eq. 4.7 weights (kept in coef[k i]) and the weighted centroid p*.
  double w_sum = 0;
  Eigen::Vector2d ps = Eigen::Vector2d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d2 = (p_.row(i).transpose() - v).squaredNorm();
    if (d2 < 1e-24) {  // on a control point: f = q_i
      std::fill(coef, coef + k * n, 0.0);
      coef[k * i] = 1;
      return;
    }
    const double w = options_.alpha == 1 ? 1 / d2 : std::pow(d2, -options_.alpha);
    coef[k * i] = w;
    w_sum += w;
    ps += w * p_.row(i).transpose();
  }
  ps /= w_sum;
  const Eigen::Vector2d x = v - ps;
  if (options_.variant == MlsVariant::affine) {
    Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector2d a = p_.row(i).transpose() - ps;
      M += coef[i] * a * a.transpose();
    }
    const double det = M.determinant();
    const bool fit = std::abs(det) > 1e-12 * M.squaredNorm();
    const Eigen::RowVector2d xm =
        fit ? Eigen::RowVector2d(x.transpose() * M.inverse()) : Eigen::RowVector2d::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const double w = coef[i];
      coef[i] = w / w_sum + w * xm.dot(p_.row(i) - ps.transpose());
    }
    return;
  }
  double mu = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    mu += coef[k * i] * (p_.row(i).transpose() - ps).squaredNorm();
  // The complex product x conj(p^_i), times w_i and the normalisation.
  const bool similarity = options_.variant == MlsVariant::similarity;
  const double scale = similarity ? (mu > 0 ? 1 / mu : 0) : 1 / w_sum;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double w = coef[k * i];
    const double ax = p_(i, 0) - ps.x(), ay = p_(i, 1) - ps.y();
    const double re = (x.x() * ax + x.y() * ay) * w * scale;
    const double im = (x.y() * ax - x.x() * ay) * w * scale;
    if (similarity) {
      coef[2 * i] = w / w_sum + re, coef[2 * i + 1] = im;
    } else {
      coef[3 * i] = w / w_sum, coef[3 * i + 1] = re, coef[3 * i + 2] = im;
    }
  }
  extra[0] = x.x(), extra[1] = x.y(), extra[2] = x.norm();
}

Eigen::Vector2d MlsPrecomputed::evaluate(const double* coef, const double* extra,
                                         const Points2& q) const {
  const Eigen::Index n = p_.rows();
  double fx = 0, fy = 0;
  switch (options_.variant) {
    case MlsVariant::affine:
      for (Eigen::Index i = 0; i < n; ++i) fx += coef[i] * q(i, 0), fy += coef[i] * q(i, 1);
      return {fx, fy};
    case MlsVariant::similarity:
      for (Eigen::Index i = 0; i < n; ++i) {
        const double cr = coef[2 * i], ci = coef[2 * i + 1];
        fx += cr * q(i, 0) - ci * q(i, 1), fy += cr * q(i, 1) + ci * q(i, 0);
      }
      return {fx, fy};
    case MlsVariant::rigid:
      break;
  }
  double gx = 0, gy = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double a = coef[3 * i], br = coef[3 * i + 1], bi = coef[3 * i + 2];
    const double qx = q(i, 0), qy = q(i, 1);
    fx += a * qx, fy += a * qy;
    gx += br * qx - bi * qy, gy += br * qy + bi * qx;
  }
  const double len = std::hypot(gx, gy);
  if (len > 0) return {fx + extra[2] * gx / len, fy + extra[2] * gy / len};
  return {fx + extra[0], fy + extra[1]};
}

void MlsPrecomputed::map_nodes(const Points2& q, std::vector<double>& out) const {
  if (q.rows() != p_.rows() || q.cols() != 2) {
    throw InvalidInput("control points: " + std::to_string(p_.rows()) + " source and " +
                       std::to_string(q.rows()) + " target points (counts must match)");
  }
  if (!q.allFinite()) throw InvalidInput("control points: non-finite value");
  const std::size_t count = static_cast<std::size_t>(nodes_.rows());
  const std::size_t per_node = static_cast<std::size_t>(per_control()) * p_.rows();
  out.resize(2 * count);
  std::vector<double> coef(stored_ ? 0 : per_node);
  double extra[3];
  for (std::size_t k = 0; k < count; ++k) {
    Eigen::Vector2d f;
    if (stored_) {
      f = evaluate(&coef_[k * per_node], &extra_[3 * k], q);
    } else {
      coefficients(nodes_.row(static_cast<Eigen::Index>(k)).transpose(), coef.data(), extra);
      f = evaluate(coef.data(), extra, q);
    }
    out[2 * k] = f.x(), out[2 * k + 1] = f.y();
  }
}

}  // namespace morphkit
