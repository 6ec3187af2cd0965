// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/loop_domain.h"

#include <utility>

#include "core/errors.h"
#include "core/geometry/closed_segments_intersect.h"
#include "core/geometry/orient2d_sign.h"

namespace morphkit {

LoopDomain::LoopDomain(const Points2& V, std::vector<std::vector<int>> loops)
    : points_(V), num_loop_vertices_(static_cast<int>(V.rows())), loops_(std::move(loops)) {
  next_.assign(static_cast<std::size_t>(num_loop_vertices_), -1);
  prev_.assign(static_cast<std::size_t>(num_loop_vertices_), -1);
  for (const std::vector<int>& loop : loops_) {
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int v = loop[k], w = loop[(k + 1) % loop.size()];
      if (v < 0 || v >= num_loop_vertices_ || w < 0 || w >= num_loop_vertices_ || next_[v] != -1)
        throw InvalidInput("LoopDomain: loops do not list every vertex once");
      next_[v] = w;
      prev_[w] = v;
    }
  }
}

bool LoopDomain::leaves_into_domain(int v, const Vec2& y) const {
  const Vec2 a = point(v), n = point(next_[v]), p = point(prev_[v]);
  if (orient2d_sign(p, a, n) >= 0) return orient2d_sign(a, n, y) > 0 && orient2d_sign(a, y, p) > 0;
  return !(orient2d_sign(a, n, y) <= 0 && orient2d_sign(a, y, p) <= 0);
}

bool LoopDomain::clear(const Vec2& x, int x_vertex, const Vec2& y, int y_vertex) const {
  if (x_vertex >= 0 && !leaves_into_domain(x_vertex, y)) return false;
  if (y_vertex >= 0 && !leaves_into_domain(y_vertex, x)) return false;
  for (const std::vector<int>& loop : loops_) {
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int u = loop[k], w = loop[(k + 1) % loop.size()];
      // An edge at an end point meets the segment only there: the segment leaves that end into
      // the domain, so it is not collinear with the edge.
      if (u == x_vertex || u == y_vertex || w == x_vertex || w == y_vertex) continue;
      if (closed_segments_intersect(x, y, point(u), point(w))) return false;
    }
  }
  for (const auto& [u, w] : walls_) {
    if (closed_segments_intersect(x, y, point(u), point(w))) return false;
  }
  return true;
}

void LoopDomain::add_wall_path(int a, const Points2& interior, int b) {
  const int first = static_cast<int>(points_.rows());
  const int m = static_cast<int>(interior.rows());
  points_.conservativeResize(first + m, 2);
  if (m > 0) points_.bottomRows(m) = interior;
  int from = a;
  for (int k = 0; k < m; ++k) {
    walls_.push_back({from, first + k});
    from = first + k;
  }
  walls_.push_back({from, b});
}

}  // namespace morphkit
