// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/match_parts.h"

#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/geometry/polygon_centroid.h"
#include "core/triangulation/min_cost_assignment.h"

namespace morphkit {
namespace {

double perimeter(const Points2& L) {
  double sum = 0.0;
  for (Eigen::Index i = 0, j = L.rows() - 1; i < L.rows(); j = i++) {
    sum += (L.row(i) - L.row(j)).norm();
  }
  return sum;
}

// (centroid x, centroid y, size, roundness) of every part in its shape's frame.
std::vector<Eigen::Vector4d> descriptors(const std::vector<PolygonWithHoles>& S) {
  double total = 0.0;
  Vec2 mean(0.0, 0.0);
  std::vector<Vec2> centroid;
  std::vector<double> area;
  for (const PolygonWithHoles& part : S) {
    centroid.push_back(polygon_centroid(part.outer));
    area.push_back(std::abs(signed_area2(part.outer)) / 2.0);
    total += area.back();
    mean += area.back() * centroid.back();
  }
  mean /= total;
  const double r = std::sqrt(total);
  std::vector<Eigen::Vector4d> out;
  for (std::size_t k = 0; k < S.size(); ++k) {
    const Vec2 c = (centroid[k] - mean) / r;
    const double L = perimeter(S[k].outer);
    out.emplace_back(c.x(), c.y(), std::sqrt(area[k]) / r, 4.0 * kPi * area[k] / (L * L));
  }
  return out;
}

}  // namespace

std::vector<int> match_parts(const std::vector<PolygonWithHoles>& P,
                             const std::vector<PolygonWithHoles>& Q) {
  const std::size_t n = P.size();
  if (Q.size() != n) {
    throw InvalidInput("match_parts: the source has " + std::to_string(n) + " parts, the target " +
                       std::to_string(Q.size()));
  }
  if (n == 0) return {};
  const std::vector<Eigen::Vector4d> dp = descriptors(P), dq = descriptors(Q);
  Eigen::MatrixXd cost(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      cost(i, j) = (dp[i] - dq[j]).squaredNorm() +
                   (P[i].holes.size() != Q[j].holes.size() ? kHoleCountPenalty : 0.0);
    }
  }
  return min_cost_assignment(cost);
}

}  // namespace morphkit
