// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/mean_loop_edge_length.h"

#include <cstddef>

namespace morphkit {

double mean_loop_edge_length(const std::vector<std::vector<int>>& loops,
                             const std::vector<Vec2>& positions) {
  double sum = 0.0;
  std::size_t edges = 0;
  for (const auto& loop : loops) {
    for (std::size_t i = 0; i < loop.size(); ++i)
      sum += (positions[loop[i]] - positions[loop[(i + 1) % loop.size()]]).norm();
    edges += loop.size();
  }
  return edges == 0 ? 0.0 : sum / static_cast<double>(edges);
}

}  // namespace morphkit
