// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>
#include <vector>

namespace morphkit {

/// The one-to-one assignment of n rows to n columns of minimum summed cost: exhaustive over all
/// permutations for n <= 8 (ties: the permutation first in lexicographic order), greedy above
/// (cheapest remaining pair first, ties to the smaller row, then column).
/// @param cost  n by n, finite.
/// @return perm with perm[i] = the column assigned to row i.
/// @throws InvalidInput if cost is not square.
std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost);

}  // namespace morphkit
