// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/match_holes.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/errors.h"
#include "core/geometry/vec2.h"

namespace morphkit {
namespace {

constexpr std::size_t kMaxExhaustive = 8;

struct LoopShape {
  Vec2 centroid;
  double area;  // unsigned
};

LoopShape loop_shape(const Points2& L) {
  double a2 = 0.0;
  Vec2 c(0.0, 0.0);
  for (Eigen::Index i = 0, j = L.rows() - 1; i < L.rows(); j = i++) {
    const double w = L(j, 0) * L(i, 1) - L(i, 0) * L(j, 1);
    a2 += w;
    c += w * Vec2(L(j, 0) + L(i, 0), L(j, 1) + L(i, 1));
  }
  return {c / (3.0 * a2), std::abs(a2) / 2.0};  // a2 != 0 for a valid (simple) loop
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
  const auto cost = [&](std::size_t i, int j) { return (dp[i] - dq[j]).squaredNorm(); };
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  if (n <= kMaxExhaustive) {
    std::vector<int> best = perm;
    double best_cost = -1.0;
    do {
      double c = 0.0;
      for (std::size_t i = 0; i < n; ++i) c += cost(i, perm[i]);
      if (best_cost < 0.0 || c < best_cost) {
        best_cost = c;
        best = perm;
      }
    } while (std::next_permutation(perm.begin(), perm.end()));
    return best;
  }
  std::vector<char> taken_p(n, 0), taken_q(n, 0);
  for (std::size_t step = 0; step < n; ++step) {
    std::size_t bi = 0;
    int bj = -1;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (taken_p[i] || taken_q[j]) continue;
        if (bj < 0 || cost(i, static_cast<int>(j)) < cost(bi, bj)) {
          bi = i;
          bj = static_cast<int>(j);
        }
      }
    }
    perm[bi] = bj;
    taken_p[bi] = taken_q[static_cast<std::size_t>(bj)] = 1;
  }
  return perm;
}

}  // namespace morphkit
