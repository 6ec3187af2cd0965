// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/refinement_smoother.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/geometry/clearly_positive.h"
#include "core/geometry/pi.h"
#include "core/geometry/triangle_angles.h"
#include "core/geometry/triangle_min_angle.h"
#include "core/refinement/angles_improve.h"
#include "core/refinement/follow_gradient.h"
#include "core/refinement/polish_angles.h"
#include "core/triangulation/mean_value_mapping.h"

namespace morphkit {
namespace {

// polish_angles() on the vertices of `tris` only, renumbered in their order (the same problem:
// the others hold no unknown and no residual), so that a small region costs in its own size.
std::vector<Vec2> polish_compact(const std::vector<std::array<int, 3>>& tris,
                                 const std::vector<Vec2>& pos, const std::vector<bool>& movable,
                                 double goal_deg, const std::vector<Vec2>& slide) {
  std::vector<int> used;
  for (const auto& tri : tris) used.insert(used.end(), tri.begin(), tri.end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  const auto local = [&](int v) {
    return static_cast<int>(std::lower_bound(used.begin(), used.end(), v) - used.begin());
  };
  std::vector<std::array<int, 3>> local_tris;
  for (const auto& [a, b, c] : tris) local_tris.push_back({local(a), local(b), local(c)});
  std::vector<Vec2> local_pos, local_slide;
  std::vector<bool> local_movable;
  for (const int v : used) {
    local_pos.push_back(pos[v]);
    local_movable.push_back(movable[v]);
    local_slide.push_back(slide[v]);
  }
  const std::vector<Vec2> moved =
      polish_angles(local_tris, local_pos, local_movable, goal_deg, 60, local_slide);
  std::vector<Vec2> result = pos;
  for (std::size_t i = 0; i < used.size(); ++i) result[used[i]] = moved[i];
  return result;
}

}  // namespace

RefinementSmoother::RefinementSmoother(RefinementMesh& mesh) : mesh_(mesh) {}

bool RefinementSmoother::try_flip_and_smooth(int a, int b) {
  return mesh_.try_flip_adapting(a, b, [this](const std::array<int, 4>& quad) {
    const auto [p, q, c, d] = quad;
    for (int sweep = 0; sweep < 2; ++sweep)
      for (const int v : {c, d, p, q}) smooth_vertex(v);
  });
}

bool RefinementSmoother::smooth_side(int side, int v) {
  const auto& P = mesh_.positions(side);
  const auto& ring = mesh_.vertex_triangles(v);
  // Ring order: in each triangle (v, x, y) counter-clockwise, y follows x around v.
  std::vector<std::array<int, 2>> pairs;
  for (const int t : ring) {
    const auto& tri = mesh_.triangle(t);
    const int k = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
    pairs.push_back({tri[(k + 1) % 3], tri[(k + 2) % 3]});
  }
  std::vector<double> best_angles, trial;
  for (const auto& [x, y] : pairs)
    for (const double a : triangle_angles(P[v], P[x], P[y])) best_angles.push_back(a * kDegrees);
  double best_min = *std::min_element(best_angles.begin(), best_angles.end());
  // The angles at p, or false as soon as a triangle is not clearly positive or an angle falls
  // below best_min (angles_improve() would refuse both): most trial points stop early.
  const auto angles_at = [&](const Vec2& p) {
    trial.clear();
    for (const auto& [x, y] : pairs) {
      if (!clearly_positive(p, P[x], P[y])) return false;
      for (const double a : triangle_angles(p, P[x], P[y])) {
        if (a * kDegrees < best_min) return false;
        trial.push_back(a * kDegrees);
      }
    }
    return true;
  };
  Vec2 best = P[v];
  bool moved = false;
  const auto try_point = [&](const Vec2& p) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return false;
    if (!angles_at(p) || !angles_improve(trial, best_angles)) return false;
    best = p;
    best_angles = trial;
    best_min = *std::min_element(best_angles.begin(), best_angles.end());
    moved = true;
    return true;
  };

  if (mesh_.is_boundary_vertex(v)) {
    // A boundary Steiner point slides along the straight boundary between its two boundary
    // neighbours, each mesh on its own: the shape stays, the spacing adapts.
    const auto [before, after] = mesh_.boundary_neighbours(v);
    const Vec2 a = P[before], b = P[after];
    const double len2 = (b - a).squaredNorm();
    if (!(len2 > 0.0) || std::abs(orient2(a, P[v], b)) > 1e-12 * len2) return false;
    const double s0 = (P[v] - a).dot(b - a) / len2;
    for (const double ds : {0.5 - s0, 0.1, -0.1, 0.04, -0.04, 0.01, -0.01}) {
      const double s = s0 + ds;
      // Angles do not see size: without the spacing floor a point could creep, sweep after
      // sweep, into a sharp corner.
      const double len = std::sqrt(len2);
      const bool spaced =
          s * len >= mesh_.min_spacing(side) && (1.0 - s) * len >= mesh_.min_spacing(side);
      if (s > 0.05 && s < 0.95 && spaced) try_point(a + s * (b - a));
    }
    return moved && mesh_.move_vertex(side, v, best);
  }

  Vec2 laplace = Vec2::Zero(), weighted = Vec2::Zero(), bisectors = Vec2::Zero();
  double area = 0.0, shortest = HUGE_VAL;
  for (const auto& [x, y] : pairs) {
    laplace += P[x];
    shortest = std::min(shortest, (P[x] - P[v]).norm());
    const double a = orient2(P[v], P[x], P[y]);
    weighted += a * (P[v] + P[x] + P[y]) / 3.0;
    area += a;
    // Angle-based (Zhou-Shimada 2000): rotate v about neighbour x onto the bisector of the ring
    // polygon's angle at x, between its ring neighbours y (next) and the previous one.
    int prev = -1;
    for (const auto& [p, q] : pairs)
      if (q == x) prev = p;
    if (prev < 0) continue;
    const Vec2 to_next = P[y] - P[x], to_prev = P[prev] - P[x];
    const double half = 0.5 * ccw_angle(to_next, to_prev);
    const Vec2 u = to_next.normalized();
    const Vec2 dir(std::cos(half) * u.x() - std::sin(half) * u.y(),
                   std::sin(half) * u.x() + std::cos(half) * u.y());
    bisectors += P[x] + (P[v] - P[x]).norm() * dir;
  }
  const double n = static_cast<double>(pairs.size());
  const Vec2 origin = P[v];
  for (const Vec2& target : {Vec2(bisectors / n), Vec2(weighted / area), Vec2(laplace / n)}) {
    for (const double step : {1.0, 0.5, 0.25}) {
      if (try_point(origin + step * (target - origin))) break;
    }
  }
  // Then climb the smallest incident angle (its numerical gradient), the optimisation-based
  // smoothing that the heuristic positions above cannot replace near caps and needles.
  const auto smallest = [&](const Vec2& p) {
    double m = 180.0;
    for (const auto& [x, y] : pairs) {
      if (!clearly_positive(p, P[x], P[y])) return -1.0;
      m = std::min(m, triangle_min_angle(p, P[x], P[y]) * kDegrees);
    }
    return m;
  };
  const bool climb = *std::min_element(best_angles.begin(), best_angles.end()) < goal_[side];
  if (climb) {
    follow_gradient(smallest, try_point, best, +1.0, 4, 1e-7 * shortest, 0.25 * shortest,
                    1e-4 * shortest);
  }
  return moved && mesh_.move_vertex(side, v, best);
}

bool RefinementSmoother::smooth_vertex(int v) {
  if (mesh_.is_boundary_vertex(v) && v < mesh_.num_input_vertices()) return false;
  const bool s = smooth_side(0, v);
  const bool t = smooth_side(1, v);
  return s || t;
}

int RefinementSmoother::smooth_all(int sweeps) {
  int moves = 0;
  for (int s = 0; s < sweeps; ++s) {
    int here = 0;
    for (int v = 0; v < mesh_.num_vertices(); ++v) here += smooth_vertex(v);
    moves += here;
    if (here == 0) break;
  }
  return moves;
}

bool RefinementSmoother::remap_interior(int from_side) {
  const int to_side = 1 - from_side;
  std::vector<bool> interior(mesh_.num_vertices());
  for (int v = 0; v < mesh_.num_vertices(); ++v) interior[v] = !mesh_.is_boundary_vertex(v);
  std::vector<Vec2> moved = mesh_.positions(to_side);
  try {
    map_interior_vertices(mesh_.triangles(), mesh_.positions(from_side), interior, moved);
  } catch (const SolverError&) {
    return false;  // an optional improvement: keep the mesh as it is
  }
  return replace_if_better(to_side, std::move(moved));
}

bool RefinementSmoother::replace_if_better(int side, std::vector<Vec2> moved,
                                           const std::vector<std::array<int, 3>>* changed) {
  double before = 180.0, after = 180.0;
  const auto& P = mesh_.positions(side);
  for (const auto& [a, b, c] : changed != nullptr ? *changed : mesh_.triangles()) {
    if (!clearly_positive(moved[a], moved[b], moved[c])) return false;
    before = std::min(before, triangle_min_angle(P[a], P[b], P[c]) * kDegrees);
    after = std::min(after, triangle_min_angle(moved[a], moved[b], moved[c]) * kDegrees);
  }
  return after > before && mesh_.set_positions(side, std::move(moved));
}

bool RefinementSmoother::polish_interior(int side, double goal_deg,
                                         const std::vector<int>* region) {
  const auto& P = mesh_.positions(side);
  const int nv = mesh_.num_vertices(), inputs = mesh_.num_input_vertices();
  std::vector<char> in_region(nv, region == nullptr);
  if (region != nullptr)
    for (const int v : *region) in_region[v] = 1;
  std::vector<bool> movable(nv);
  for (int v = 0; v < nv; ++v) movable[v] = in_region[v] && !mesh_.is_boundary_vertex(v);
  // Boundary Steiner points (of every loop, holes included) slide along the input edge they lie
  // on, from its first corner (start) along slide, the vector to its second corner.
  std::vector<Vec2> slide(nv, Vec2::Zero());
  std::vector<int> start(nv, -1);
  for (const std::vector<int>& boundary : mesh_.loops()) {
    const int n = static_cast<int>(boundary.size());
    for (int i = 0; i < n; ++i) {
      const int v = boundary[i];
      if (v < inputs || !in_region[v]) continue;
      int j = i, k = i;
      while (boundary[j] >= inputs) j = (j + n - 1) % n;
      while (boundary[k] >= inputs) k = (k + 1) % n;
      start[v] = boundary[j];
      slide[v] = P[boundary[k]] - P[boundary[j]];
    }
  }
  // The triangles without a moving vertex keep their angles: they need no residuals.
  std::vector<std::array<int, 3>> tris;
  for (const auto& tri : mesh_.triangles())
    if (in_region[tri[0]] || in_region[tri[1]] || in_region[tri[2]]) tris.push_back(tri);
  std::vector<Vec2> moved = region == nullptr ? polish_angles(tris, P, movable, goal_deg, 60, slide)
                                              : polish_compact(tris, P, movable, goal_deg, slide);
  for (int v = 0; v < nv; ++v) {
    if (start[v] < 0 || moved[v] == P[v]) continue;
    const Vec2 c0 = P[start[v]], d = slide[v];
    moved[v] = c0 + (moved[v] - c0).dot(d) / d.squaredNorm() * d;  // back onto the edge line
  }
  for (const std::vector<int>& boundary : mesh_.loops()) {
    const int n = static_cast<int>(boundary.size());
    for (int i = 0; i < n; ++i) {
      const int a = boundary[i], b = boundary[(i + 1) % n];
      if ((start[a] >= 0 || start[b] >= 0) &&
          !((moved[b] - moved[a]).norm() >= mesh_.min_spacing(side)))
        return false;  // a boundary point slid into its neighbour
    }
  }
  return replace_if_better(side, std::move(moved), region != nullptr ? &tris : nullptr);
}

void RefinementSmoother::improve_around(int v, int* flips, int* moves) {
  std::vector<int> region = mesh_.neighbours(v);
  region.push_back(v);
  for (const int u : mesh_.neighbours(v)) {
    const std::vector<int> more = mesh_.neighbours(u);
    region.insert(region.end(), more.begin(), more.end());
  }
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  const auto local_flips = [&] {
    std::vector<std::array<int, 2>> stack;
    for (const int u : region)
      for (const int t : mesh_.vertex_triangles(u))
        for (int k = 0; k < 3; ++k)
          stack.push_back({mesh_.triangle(t)[k], mesh_.triangle(t)[(k + 1) % 3]});
    std::sort(stack.begin(), stack.end());
    stack.erase(std::unique(stack.begin(), stack.end()), stack.end());
    return mesh_.flip_edges(std::move(stack));
  };
  int f = local_flips(), m = 0;
  for (int sweep = 0; sweep < 3; ++sweep) {
    int here = 0;
    for (const int u : region) here += smooth_vertex(u);
    m += here;
    if (here == 0) break;
    f += local_flips();
  }
  if (flips) *flips += f;
  if (moves) *moves += m;
}

}  // namespace morphkit
