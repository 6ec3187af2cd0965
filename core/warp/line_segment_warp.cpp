// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/warp/line_segment_warp.h"

#include <cmath>
#include <string>

#include "core/errors.h"

namespace morphkit {
namespace {

Eigen::Vector2d perp(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

void check_segments(const Points2& S, const char* which) {
  if (!S.allFinite()) throw InvalidInput(std::string(which) + " segments: non-finite coordinate");
  for (Eigen::Index k = 0; 2 * k < S.rows(); ++k) {
    const double len = (S.row(2 * k + 1) - S.row(2 * k)).norm();
    if (!(len > 1e-9)) {
      throw InvalidInput(std::string(which) + " segment " + std::to_string(k) +
                         " has zero length (its two end points coincide)");
    }
  }
}

}  // namespace

LineSegmentWarp::LineSegmentWarp(Points2 from, Points2 to, BeierNeelyOptions options)
    : from_(std::move(from)), to_(std::move(to)), options_(options) {
  if (from_.rows() != to_.rows()) {
    throw InvalidInput("line segments: " + std::to_string(from_.rows() / 2) + " source and " +
                       std::to_string(to_.rows() / 2) + " target segments (counts must match)");
  }
  if (from_.rows() == 0 || from_.rows() % 2 != 0) {
    throw InvalidInput("line segments: expected at least one segment of two end points");
  }
  if (!(options_.a > 0) || !(options_.b >= 0) || !(options_.p >= 0) || !std::isfinite(options_.a) ||
      !std::isfinite(options_.b) || !std::isfinite(options_.p)) {
    throw InvalidInput("line segments: need a > 0, b >= 0 and p >= 0");
  }
  check_segments(from_, "source");
  check_segments(to_, "target");
}

Eigen::Vector2d LineSegmentWarp::map(const Eigen::Vector2d& x) const {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight_sum = 0;
  for (Eigen::Index k = 0; 2 * k < from_.rows(); ++k) {
    const Eigen::Vector2d P = from_.row(2 * k).transpose(), Q = from_.row(2 * k + 1).transpose();
    const Eigen::Vector2d P2 = to_.row(2 * k).transpose(), Q2 = to_.row(2 * k + 1).transpose();
    const Eigen::Vector2d d = Q - P, d2 = Q2 - P2;
    const double len2 = d.squaredNorm(), len = std::sqrt(len2);
    const double u = (x - P).dot(d) / len2;       // eq. 4.1
    const double v = (x - P).dot(perp(d)) / len;  // eq. 4.2
    const Eigen::Vector2d mapped = P2 + u * d2 + v * perp(d2) / d2.norm();
    const double dist = u < 0 ? (x - P).norm() : u > 1 ? (x - Q).norm() : std::abs(v);
    const double w = std::pow(std::pow(len, options_.p) / (options_.a + dist), options_.b);
    sum += w * (mapped - x);
    weight_sum += w;
  }
  return weight_sum > 0 ? Eigen::Vector2d(x + sum / weight_sum) : x;
}

}  // namespace morphkit
