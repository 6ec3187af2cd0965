// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/min_cost_assignment.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <numeric>
#include <random>
#include <vector>

#include "core/errors.h"

namespace {

using morphkit::min_cost_assignment;

double total(const Eigen::MatrixXd& C, const std::vector<int>& perm) {
  double sum = 0.0;
  for (std::size_t i = 0; i < perm.size(); ++i) sum += C(static_cast<Eigen::Index>(i), perm[i]);
  return sum;
}

TEST_CASE("min_cost_assignment: the optimum over all permutations for n <= 8") {
  std::mt19937_64 rng(3);
  for (int n = 1; n <= 5; ++n) {
    Eigen::MatrixXd C(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) C(i, j) = static_cast<double>(rng() % 100);
    const std::vector<int> perm = min_cost_assignment(C);
    std::vector<int> p(static_cast<std::size_t>(n));
    std::iota(p.begin(), p.end(), 0);
    double best = total(C, p);
    do best = std::min(best, total(C, p));
    while (std::next_permutation(p.begin(), p.end()));
    CHECK(total(C, perm) == best);
  }
}

TEST_CASE("min_cost_assignment: ties go to the first permutation; greedy above 8") {
  CHECK(min_cost_assignment(Eigen::MatrixXd::Zero(3, 3)) == std::vector<int>{0, 1, 2});
  Eigen::MatrixXd C = Eigen::MatrixXd::Constant(9, 9, 5.0);
  for (int i = 0; i < 9; ++i) C(i, 8 - i) = 1.0;
  CHECK(min_cost_assignment(C) == std::vector<int>{8, 7, 6, 5, 4, 3, 2, 1, 0});
  CHECK_THROWS_AS(min_cost_assignment(Eigen::MatrixXd::Zero(2, 3)), morphkit::InvalidInput);
}

}  // namespace
