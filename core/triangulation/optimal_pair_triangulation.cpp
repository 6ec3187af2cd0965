// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/optimal_pair_triangulation.h"

#include <algorithm>

namespace morphkit {
namespace {

double min_angle(const Vec2& a, const Vec2& b, const Vec2& c) {
  return std::min({angle_between(b - a, c - a), angle_between(c - b, a - b),
                   angle_between(a - c, b - c)});
}

}  // namespace

std::optional<std::vector<std::array<int, 3>>> optimal_pair_triangulation(
    const std::vector<Vec2>& p, const std::vector<Vec2>& q, const PolygonVisibility& vp,
    const PolygonVisibility& vq) {
  const int n = static_cast<int>(p.size());
  // usable[i*n+j]: (i, j) is a polygon edge or a diagonal of both polygons.
  std::vector<char> seen_p(n * n, 0), usable(n * n, 0);
  for (int i = 0; i < n; ++i)
    for (int j : vp.visible_vertices(i)) seen_p[i * n + j] = 1;
  for (int i = 0; i < n; ++i)
    for (int j : vq.visible_vertices(i))
      if (seen_p[i * n + j]) usable[i * n + j] = usable[j * n + i] = 1;
  for (int i = 0; i < n; ++i) usable[i * n + (i + 1) % n] = usable[((i + 1) % n) * n + i] = 1;

  constexpr double kNone = -1.0;
  std::vector<double> best(n * n, kNone);  // best[i*n+j], i < j: sub-polygon i..j solved
  std::vector<int> pick(n * n, -1);
  for (int i = 0; i + 1 < n; ++i) best[i * n + i + 1] = M_PI;
  for (int len = 2; len < n; ++len) {
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      if (!usable[i * n + j]) continue;
      double value = kNone;
      int arg = -1;
      for (int k = i + 1; k < j; ++k) {
        const double left = best[i * n + k], right = best[k * n + j];
        if (left <= kNone || right <= kNone) continue;
        if (orient2(p[i], p[k], p[j]) <= 0 || orient2(q[i], q[k], q[j]) <= 0) continue;
        const double v = std::min({left, right, min_angle(p[i], p[k], p[j]), min_angle(q[i], q[k], q[j])});
        if (v > value) {
          value = v;
          arg = k;
        }
      }
      best[i * n + j] = value;
      pick[i * n + j] = arg;
    }
  }
  if (best[n - 1] <= 0.0) return std::nullopt;
  std::vector<std::array<int, 3>> tris;
  std::vector<std::pair<int, int>> todo{{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 2) continue;
    const int k = pick[i * n + j];
    tris.push_back({i, k, j});
    todo.push_back({i, k});
    todo.push_back({k, j});
  }
  return tris;
}

}  // namespace morphkit
