// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/geometry/vec2.h"

namespace morphkit {

/// The mean length of the edges of closed vertex loops: each loop is a cyclic list of indices
/// into `positions` (its last vertex joins its first). @return the sum of all loops' edge
/// lengths over their number of edges, in the units of `positions`; 0 without edges.
double mean_loop_edge_length(const std::vector<std::vector<int>>& loops,
                             const std::vector<Vec2>& positions);

}  // namespace morphkit
