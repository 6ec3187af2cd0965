// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "core/triangulation/loop_domain.h"

namespace morphkit {

/// Polylines inside a domain between loop vertices (the triangulation is built once, for any
/// number of queries on the unchanged domain). path(a, b): a polyline from loop vertex a to loop
/// vertex b that touches no loop and no wall except at its two ends, with few bends: the sleeve of
/// triangles crossed by the shortest dual path (fewest triangles) in the constrained Delaunay
/// triangulation of the domain and its walls (cdt_domain()), through the midpoints of the crossed
/// edges, then shortened greedily: from each kept point, skip ahead while LoopDomain::clear() still
/// accepts the segment to the next point (string pulling; the raw sleeve path is kept should the
/// pulled one not be simple). path() returns #m by 2 interior points (bends) from a to b, m >= 0;
/// nullopt when no such path exists (a and b on different faces of the domain cut by its walls).
class DomainPaths {
public:
  /// @throws InvalidInput if the loops and walls intersect (cdt_domain()).
  explicit DomainPaths(const LoopDomain& domain);
  std::optional<Points2> path(int a, int b) const;

private:
  const LoopDomain& domain_;
  Triangles triangles_;
  std::set<std::pair<int, int>> constrained_;
  std::map<std::pair<int, int>, std::vector<int>> by_edge_;
};

}  // namespace morphkit
