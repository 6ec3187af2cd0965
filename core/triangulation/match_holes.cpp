// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/match_holes.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/geometry/polygon_centroid.h"
#include "core/triangulation/min_cost_assignment.h"

namespace morphkit {
namespace {

struct LoopShape {
  Vec2 centroid;
  double area;  // unsigned
};

LoopShape loop_shape(const Points2& L) {
  return {polygon_centroid(L), std::abs(signed_area2(L)) / 2.0};
}

// (centroid, size) of every hole in its shape's frame.
std::vector<Eigen::Vector3d> descriptors(const PolygonWithHoles& S) {
  const LoopShape outer = loop_shape(S.outer);
  const double r = std::sqrt(outer.area);
  std::vector<Eigen::Vector3d> out;
  for (const Points2& h : S.holes) {
    const LoopShape s = loop_shape(h);
    const Vec2 c = (s.centroid - outer.centroid) / r;
    out.emplace_back(c.x(), c.y(), std::sqrt(s.area) / r);
  }
  return out;
}

}  // namespace

std::vector<int> match_holes(const PolygonWithHoles& P, const PolygonWithHoles& Q) {
  const std::size_t n = P.holes.size();
  if (Q.holes.size() != n) {
    throw InvalidInput("match_holes: the source has " + std::to_string(n) + " holes, the target " +
                       std::to_string(Q.holes.size()));
  }
  const std::vector<Eigen::Vector3d> dp = descriptors(P), dq = descriptors(Q);
  Eigen::MatrixXd cost(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) cost(i, j) = (dp[i] - dq[j]).squaredNorm();
  }
  return min_cost_assignment(cost);
}

}  // namespace morphkit
