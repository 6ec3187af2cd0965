// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/domain_paths.h"

#include <algorithm>
#include <deque>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "core/geometry/closed_segments_intersect.h"
#include "core/triangulation/cdt_cgal.h"

namespace morphkit {
namespace {

using Edge = std::pair<int, int>;

Edge key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// Triangles crossed by a fewest-triangles dual path from a triangle at a to a triangle at b, not
// crossing constraints, as the crossed edges in order; nullopt if none.
std::optional<std::vector<Edge>> dual_path(const Triangles& F, const std::set<Edge>& constrained,
                                           const std::map<Edge, std::vector<int>>& by_edge, int a,
                                           int b) {
  const int nf = static_cast<int>(F.rows());
  const auto has = [&](int f, int v) { return F(f, 0) == v || F(f, 1) == v || F(f, 2) == v; };
  std::vector<int> parent(static_cast<std::size_t>(nf), -2);
  std::vector<Edge> via(static_cast<std::size_t>(nf));
  std::deque<int> queue;
  for (int f = 0; f < nf; ++f) {
    if (has(f, a)) {
      parent[f] = -1;
      queue.push_back(f);
    }
  }
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    if (has(f, b)) {
      std::vector<Edge> crossed;
      for (int g = f; parent[g] >= 0; g = parent[g]) crossed.push_back(via[g]);
      std::reverse(crossed.begin(), crossed.end());
      return crossed;
    }
    for (int k = 0; k < 3; ++k) {
      const Edge e = key(F(f, k), F(f, (k + 1) % 3));
      if (constrained.count(e)) continue;
      for (const int g : by_edge.at(e)) {
        if (parent[g] != -2) continue;
        parent[g] = f;
        via[g] = e;
        queue.push_back(g);
      }
    }
  }
  return std::nullopt;
}

bool simple_polyline(const std::vector<Vec2>& p) {
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    for (std::size_t j = i + 2; j + 1 < p.size(); ++j) {
      if (closed_segments_intersect(p[i], p[i + 1], p[j], p[j + 1])) return false;
    }
  }
  return true;
}

// Greedy string pulling: from each kept point, advance while the next point is still seen.
std::optional<std::vector<Vec2>> pulled(const LoopDomain& domain, const std::vector<Vec2>& p, int a,
                                        int b) {
  const int last = static_cast<int>(p.size()) - 1;
  const auto vertex_of = [&](int i) { return i == 0 ? a : i == last ? b : -1; };
  std::vector<Vec2> out{p[0]};
  for (int i = 0; i < last;) {
    if (!domain.clear(p[i], vertex_of(i), p[i + 1], vertex_of(i + 1))) {
      return std::nullopt;  // a rounded midpoint left the sleeve
    }
    int j = i + 1;
    while (j < last && domain.clear(p[i], vertex_of(i), p[j + 1], vertex_of(j + 1))) ++j;
    out.push_back(p[j]);
    i = j;
  }
  return out;
}

}  // namespace

DomainPaths::DomainPaths(const LoopDomain& domain)
    : domain_(domain), triangles_(cdt_domain(domain.points(), domain.loops(), domain.walls())) {
  for (const std::vector<int>& loop : domain.loops()) {
    for (std::size_t k = 0; k < loop.size(); ++k) {
      constrained_.insert(key(loop[k], loop[(k + 1) % loop.size()]));
    }
  }
  for (const auto& [u, w] : domain.walls()) constrained_.insert(key(u, w));
  for (Eigen::Index f = 0; f < triangles_.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      by_edge_[key(triangles_(f, k), triangles_(f, (k + 1) % 3))].push_back(static_cast<int>(f));
    }
  }
}

std::optional<Points2> DomainPaths::path(int a, int b) const {
  const std::optional<std::vector<Edge>> crossed =
      dual_path(triangles_, constrained_, by_edge_, a, b);
  if (!crossed) return std::nullopt;
  std::vector<Vec2> raw{domain_.point(a)};
  for (const auto& [u, w] : *crossed) raw.push_back(0.5 * (domain_.point(u) + domain_.point(w)));
  raw.push_back(domain_.point(b));
  std::optional<std::vector<Vec2>> path = pulled(domain_, raw, a, b);
  if (!path || !simple_polyline(*path)) {
    if (!simple_polyline(raw)) return std::nullopt;
    path = raw;
  }
  Points2 interior(static_cast<Eigen::Index>(path->size() - 2), 2);
  for (std::size_t k = 1; k + 1 < path->size(); ++k) {
    interior.row(static_cast<Eigen::Index>(k - 1)) = (*path)[k].transpose();
  }
  return interior;
}

}  // namespace morphkit
