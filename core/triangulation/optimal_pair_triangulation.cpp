// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/optimal_pair_triangulation.h"

#include <algorithm>

#include "core/geometry/pi.h"
#include "core/geometry/triangle_min_angle.h"

namespace morphkit {
namespace {

std::vector<std::vector<int>> all_sight_lines(const PolygonVisibility& v, int n) {
  std::vector<std::vector<int>> seen(n);
  for (int i = 0; i < n; ++i) seen[i] = v.visible_vertices(i);
  return seen;
}

}  // namespace

SteinerFreeTable::SteinerFreeTable(const std::vector<Vec2>& p, const std::vector<Vec2>& q,
                                   const PolygonVisibility& vp, const PolygonVisibility& vq)
    : SteinerFreeTable(p, q, all_sight_lines(vp, static_cast<int>(p.size())),
                       all_sight_lines(vq, static_cast<int>(q.size()))) {}

SteinerFreeTable::SteinerFreeTable(const std::vector<Vec2>& p, const std::vector<Vec2>& q,
                                   const std::vector<std::vector<int>>& seen_p,
                                   const std::vector<std::vector<int>>& seen_q)
    : n_(static_cast<int>(p.size())), best_(n_ * n_, 0.0), pick_(n_ * n_, -1) {
  const int n = n_;
  // usable[i*n+j]: (i, j) is a polygon edge or a diagonal of both polygons.
  std::vector<char> in_p(n * n, 0), usable(n * n, 0);
  for (int i = 0; i < n; ++i)
    for (int j : seen_p[i]) in_p[i * n + j] = 1;
  for (int i = 0; i < n; ++i)
    for (int j : seen_q[i])
      if (in_p[i * n + j]) usable[i * n + j] = usable[j * n + i] = 1;
  for (int i = 0; i < n; ++i) {
    usable[i * n + (i + 1) % n] = usable[((i + 1) % n) * n + i] = 1;
    best_[i * n + 1] = kPi;
  }
  // The apex k of the triangle on chord (i, j) must itself be joined to i by a usable chord:
  // iterate over those only (by offset from i), which makes the programme O(chords x degree).
  std::vector<std::vector<int>> offsets(n);
  for (int i = 0; i < n; ++i)
    for (int m = 1; m < n; ++m)
      if (usable[i * n + (i + m) % n]) offsets[i].push_back(m);
  for (int len = 2; len < n; ++len) {
    for (int i = 0; i < n; ++i) {
      const int j = (i + len) % n;
      if (!usable[i * n + j]) continue;
      double value = 0.0;
      int arg = -1;
      for (const int m : offsets[i]) {
        if (m >= len) break;
        const int k = (i + m) % n;
        const double left = best_[i * n + m], right = best_[k * n + len - m];
        if (left <= value || right <= value) continue;
        if (orient2(p[i], p[k], p[j]) <= 0 || orient2(q[i], q[k], q[j]) <= 0) continue;
        const double v = std::min({left, right, triangle_min_angle(p[i], p[k], p[j]),
                                   triangle_min_angle(q[i], q[k], q[j])});
        if (v > value) {
          value = v;
          arg = k;
        }
      }
      best_[i * n + len] = value;
      pick_[i * n + len] = arg;
    }
  }
}

std::vector<std::array<int, 3>> SteinerFreeTable::triangles(int i, int j) const {
  std::vector<std::array<int, 3>> tris;
  std::vector<std::pair<int, int>> todo{{i, j}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    if (length(a, b) < 2) continue;
    const int k = pick_[a * n_ + length(a, b)];
    tris.push_back({a, k, b});
    todo.push_back({a, k});
    todo.push_back({k, b});
  }
  return tris;
}

std::optional<std::vector<std::array<int, 3>>> optimal_pair_triangulation(
    const std::vector<Vec2>& p, const std::vector<Vec2>& q, const PolygonVisibility& vp,
    const PolygonVisibility& vq) {
  const SteinerFreeTable table(p, q, vp, vq);
  const int n = static_cast<int>(p.size());
  if (!table.solvable(0, n - 1)) return std::nullopt;
  return table.triangles(0, n - 1);
}

}  // namespace morphkit
