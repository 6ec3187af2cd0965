// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/keyframe_spline.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"

namespace morphkit {
namespace {

// The Bessel tangent at a knot with neighbours at distances h0 (before) and h1 (after), and
// difference quotients d0 and d1 on either side.
Eigen::VectorXd bessel(double h0, const Eigen::VectorXd& d0, double h1, const Eigen::VectorXd& d1) {
  return (h1 * d0 + h0 * d1) / (h0 + h1);
}

}  // namespace

KeyframeSpline::KeyframeSpline(std::vector<double> knots, Eigen::MatrixXd values, bool periodic)
    : knots_(std::move(knots)), values_(std::move(values)) {
  const int n = static_cast<int>(knots_.size());
  if (n < 2 || (periodic && n < 3)) {
    throw InvalidInput("a keyframe spline needs at least " + std::string(periodic ? "3" : "2") +
                       " knots");
  }
  if (values_.cols() != n) {
    throw InvalidInput(std::to_string(values_.cols()) + " keyframe values for " +
                       std::to_string(n) + " knots");
  }
  for (int j = 0; j < n; ++j) {
    if (!std::isfinite(knots_[j]) || (j > 0 && !(knots_[j] > knots_[j - 1]))) {
      throw InvalidInput("keyframe times must be finite and strictly increasing");
    }
  }
  std::vector<double> h(n - 1);
  std::vector<Eigen::VectorXd> d(n - 1);
  for (int j = 0; j + 1 < n; ++j) {
    h[j] = knots_[j + 1] - knots_[j];
    d[j] = (values_.col(j + 1) - values_.col(j)) / h[j];
  }
  tangents_.resize(values_.rows(), n);
  for (int j = 1; j + 1 < n; ++j) tangents_.col(j) = bessel(h[j - 1], d[j - 1], h[j], d[j]);
  if (periodic) {
    // Knot n - 1 is knot 0 one period on: its neighbour before is knot n - 2, after knot 1.
    tangents_.col(0) = bessel(h[n - 2], d[n - 2], h[0], d[0]);
    tangents_.col(n - 1) = tangents_.col(0);
  } else if (n == 2) {
    tangents_.col(0) = tangents_.col(1) = d[0];
  } else {
    tangents_.col(0) = 1.5 * d[0] - 0.5 * tangents_.col(1);
    tangents_.col(n - 1) = 1.5 * d[n - 2] - 0.5 * tangents_.col(n - 2);
  }
}

int KeyframeSpline::segment(const std::vector<double>& knots, double t) {
  const int last = static_cast<int>(knots.size()) - 2;
  const auto it = std::upper_bound(knots.begin(), knots.end(), t);
  const int j = static_cast<int>(it - knots.begin()) - 1;
  return std::clamp(j, 0, last);
}

void KeyframeSpline::evaluate(double t, Eigen::VectorXd& out) const {
  t = std::clamp(t, knots_.front(), knots_.back());
  const int j = segment(knots_, t);
  if (t == knots_[j]) {
    out = values_.col(j);
    return;
  }
  if (t == knots_[j + 1]) {
    out = values_.col(j + 1);
    return;
  }
  const double h = knots_[j + 1] - knots_[j], s = (t - knots_[j]) / h;
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  out = h00 * values_.col(j) + (h10 * h) * tangents_.col(j) + h01 * values_.col(j + 1) +
        (h11 * h) * tangents_.col(j + 1);
}

Eigen::VectorXd KeyframeSpline::derivative(double t) const {
  t = std::clamp(t, knots_.front(), knots_.back());
  const int j = segment(knots_, t);
  const double h = knots_[j + 1] - knots_[j], s = (t - knots_[j]) / h;
  const double s2 = s * s;
  const double g00 = 6 * s2 - 6 * s, g10 = 3 * s2 - 4 * s + 1, g01 = -6 * s2 + 6 * s,
               g11 = 3 * s2 - 2 * s;
  return (g00 / h) * values_.col(j) + g10 * tangents_.col(j) + (g01 / h) * values_.col(j + 1) +
         g11 * tangents_.col(j + 1);
}

}  // namespace morphkit
