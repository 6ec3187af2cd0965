// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/convex_pair_triangulation.h"

#include <map>
#include <utility>

#include "core/errors.h"
#include "core/geometry/polygon_angles.h"
#include "core/triangulation/cdt_cgal.h"
#include "core/triangulation/mean_value_mapping.h"

namespace morphkit {
namespace {

// The straight sides of a polygon: side s runs from the s-th corner (non-flat vertex) to the next.
// A corner lies on two sides, a flat vertex on one.
class StraightSides {
public:
  explicit StraightSides(const std::vector<Vec2>& poly) : side_(poly.size(), {-1, -1}) {
    const int n = static_cast<int>(poly.size());
    int first = -1;
    for (int i = 0; i < n && first < 0; ++i)
      if (!is_flat_angle(interior_angle(poly, i))) first = i;
    if (first < 0) return;  // degenerate; cannot happen for a polygon with area
    int side = 0;
    for (int step = 0; step < n; ++step) {
      const int i = (first + step) % n;
      if (step > 0 && !is_flat_angle(interior_angle(poly, i))) {
        side_[i] = {side, side + 1};
        ++side;
      } else {
        side_[i] = {side, side};
      }
    }
    side_[first] = {side, 0};  // the first corner closes the last side
  }

  bool share_side(int i, int j) const {
    const auto [a, b] = side_[i];
    const auto [c, d] = side_[j];
    return a == c || a == d || b == c || b == d;
  }

private:
  std::vector<std::pair<int, int>> side_;
};

struct EdgeSlot {
  int tri;
  int opposite;  // index (0..2) of the vertex opposite the edge in `tri`
};

}  // namespace

PairTriangulation triangulate_convex_pair(const std::vector<Vec2>& free,
                                          const std::vector<Vec2>& convex) {
  const int n = static_cast<int>(free.size());
  Points2 V(n, 2);
  for (int i = 0; i < n; ++i) V.row(i) = free[i].transpose();
  const Triangles F = cdt_polygon(V);
  std::vector<std::array<int, 3>> tris(F.rows());
  for (Eigen::Index t = 0; t < F.rows(); ++t) tris[t] = {F(t, 0), F(t, 1), F(t, 2)};

  std::vector<Vec2> pos_free = free, pos_convex = convex;
  const StraightSides convex_sides(convex), free_sides(free);
  auto bad_in_convex = [&](int i, int j) {
    return i < n && j < n && convex_sides.share_side(i, j);
  };
  auto bad_in_free = [&](int i, int j) { return i < n && j < n && free_sides.share_side(i, j); };

  // Remove every interior edge that joins two vertices of one straight side; each step removes
  // one such edge and adds none, so this terminates.
  for (;;) {
    std::map<std::pair<int, int>, std::vector<EdgeSlot>> edges;
    for (int t = 0; t < static_cast<int>(tris.size()); ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = tris[t][(k + 1) % 3], b = tris[t][(k + 2) % 3];
        edges[{std::min(a, b), std::max(a, b)}].push_back({t, k});
      }
    bool changed = false;
    for (const auto& [edge, slots] : edges) {
      if (slots.size() != 2) continue;
      const bool in_convex = bad_in_convex(edge.first, edge.second);
      if (!in_convex && !bad_in_free(edge.first, edge.second)) continue;
      const auto [ta, ka] = slots[0];
      const auto [tb, kb] = slots[1];
      const int i = tris[ta][(ka + 1) % 3], j = tris[ta][(ka + 2) % 3], x = tris[ta][ka];
      const int y = tris[tb][kb];
      if (!in_convex && !bad_in_convex(x, y) && !bad_in_free(x, y) &&
          orient2(pos_free[x], pos_free[i], pos_free[y]) > 0 &&
          orient2(pos_free[y], pos_free[j], pos_free[x]) > 0) {
        tris[ta] = {x, i, y};
        tris[tb] = {y, j, x};
      } else {
        const int m = static_cast<int>(pos_free.size());
        pos_free.push_back(0.5 * (pos_free[i] + pos_free[j]));
        pos_convex.push_back(Vec2::Zero());
        tris[ta] = {i, m, x};
        tris[tb] = {j, m, y};
        tris.push_back({m, j, x});
        tris.push_back({m, i, y});
      }
      changed = true;
      break;
    }
    if (!changed) break;
  }

  std::vector<bool> interior(pos_free.size(), false);
  for (size_t i = n; i < pos_free.size(); ++i) interior[i] = true;
  map_interior_vertices(tris, pos_free, interior, pos_convex);

  for (const auto& t : tris) {
    if (!(orient2(pos_free[t[0]], pos_free[t[1]], pos_free[t[2]]) > 0) ||
        !(orient2(pos_convex[t[0]], pos_convex[t[1]], pos_convex[t[2]]) > 0))
      throw SolverError(
          "compatible triangulation: degenerate triangle in a final sub-polygon pair");
  }
  PairTriangulation out;
  out.triangles = std::move(tris);
  out.steiner_first.assign(pos_free.begin() + n, pos_free.end());
  out.steiner_second.assign(pos_convex.begin() + n, pos_convex.end());
  return out;
}

}  // namespace morphkit
