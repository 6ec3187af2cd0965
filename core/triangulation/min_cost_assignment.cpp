// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/min_cost_assignment.h"

#include <algorithm>
#include <numeric>

#include "core/errors.h"

namespace morphkit {
namespace {

constexpr std::size_t kMaxExhaustive = 8;

}  // namespace

std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost) {
  if (cost.rows() != cost.cols()) throw InvalidInput("min_cost_assignment: cost is not square");
  const std::size_t n = static_cast<std::size_t>(cost.rows());
  const auto c = [&](std::size_t i, int j) { return cost(static_cast<Eigen::Index>(i), j); };
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  if (n <= kMaxExhaustive) {
    std::vector<int> best = perm;
    double best_cost = 0.0;
    bool first = true;
    do {
      double sum = 0.0;
      for (std::size_t i = 0; i < n; ++i) sum += c(i, perm[i]);
      if (first || sum < best_cost) {
        best_cost = sum;
        best = perm;
        first = false;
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
        if (bj < 0 || c(i, static_cast<int>(j)) < c(bi, bj)) {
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
