// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/compatible_remesh.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <tuple>
#include <vector>

#include "core/geometry/clearly_positive.h"
#include "core/refinement/follow_gradient.h"

namespace morphkit {
namespace {

double length(const RefinementMesh& m, int side, int a, int b) {
  return (m.position(side, a) - m.position(side, b)).norm();
}

// The squared mean-ratio shape measure (l0^2 + l1^2 + l2^2) / (2 sqrt(3) area) of a
// counter-clockwise triangle: 4 when equilateral, infinite when degenerate or clockwise.
double shape_energy(const Vec2& a, const Vec2& b, const Vec2& c) {
  if (!clearly_positive(a, b, c)) return HUGE_VAL;
  const double e = ((b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm()) /
                   (std::sqrt(3.0) * orient2(a, b, c));
  return e * e;
}

// Ideal triangle count at vertex v: 6 inside; at a boundary vertex its corner, averaged over
// both meshes, over 60 degrees, at least 1.
int ideal_triangles(const RefinementMesh& m, int v) {
  if (!m.is_boundary_vertex(v)) return 6;
  const double corner = 0.5 * (m.interior_angle(0, v) + m.interior_angle(1, v));
  return std::max(1, static_cast<int>(std::lround(corner / 60.0)));
}

// Flips the interior edge a-b when the quadrilateral around it is strictly convex in both meshes
// and the flip brings its four vertices closer to their ideal valence (the sum of squared
// differences between a vertex's triangle count and ideal_triangles() drops; on a tie, the
// squared mean-ratio measure of the two triangles over both meshes must drop). Connectivity
// only: angles may drop until the vertices are relaxed. @return whether it flipped.
bool try_valence_flip(RefinementMesh& m, int a, int b) {
  const auto quad = m.flip_quad(a, b);
  if (!quad) return false;
  const int c = quad->c, d = quad->d;
  const auto deviation = [&](int v, int change) {
    const int k = static_cast<int>(m.vertex_triangles(v).size()) + change - ideal_triangles(m, v);
    return k * k;
  };
  const int before = deviation(a, 0) + deviation(b, 0) + deviation(c, 0) + deviation(d, 0);
  const int after = deviation(a, -1) + deviation(b, -1) + deviation(c, 1) + deviation(d, 1);
  // Shape: the squared mean-ratio measure of the two triangles, summed over both meshes.
  double shape_before = 0.0, shape_after = 0.0;
  for (int side = 0; side < 2; ++side) {
    const auto& P = m.positions(side);
    shape_before += shape_energy(P[a], P[b], P[c]) + shape_energy(P[b], P[a], P[d]);
    shape_after += shape_energy(P[c], P[a], P[d]) + shape_energy(P[d], P[b], P[c]);
  }
  if (after > before || (after == before && !(shape_after < shape_before * (1.0 - 1e-9))) ||
      (after < before && shape_after > 4.0 * shape_before))
    return false;
  return m.flip(a, b);
}

// try_valence_flip() on every interior edge, sweeping until none flips (at most 10 sweeps).
// @return the number of flips.
int valence_flip_all(RefinementMesh& m) {
  int flips = 0;
  for (int sweep = 0; sweep < 10; ++sweep) {
    int here = 0;
    for (int t = 0; t < m.num_triangles(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = m.triangle(t)[k], b = m.triangle(t)[(k + 1) % 3];
        if (a < b) here += try_valence_flip(m, a, b);
      }
    flips += here;
    if (here == 0) break;
  }
  return flips;
}

// Moves vertex v in mesh `side` to lower the sum, over its triangles, of the squared mean-ratio
// shape measure: first toward the area-weighted centroid of its triangles' centroids (the whole
// way, half or a quarter), then down the measure's numerical gradient. A boundary Steiner point
// moves only toward the midpoint of its boundary neighbours (on its straight boundary); input
// boundary vertices never move. Angles may drop (shape relaxation, not the angle-guarded
// smoothing of RefinementSmoother). @return whether it moved.
bool relax_vertex(RefinementMesh& m, int side, int v) {
  if (m.is_boundary_vertex(v) && v < m.num_input_vertices()) return false;
  const auto& P = m.positions(side);
  const auto& ring = m.vertex_triangles(v);
  // The local energy: the sum over v's triangles of the squared mean-ratio shape measure
  // E = (l0^2 + l1^2 + l2^2) / (2 sqrt(3) area), 2 for an equilateral triangle and infinite
  // for a degenerate one (a barrier: no step can fold a triangle).
  const auto energy = [&](const Vec2& p) {
    double sum = 0.0;
    for (const int t : ring) {
      const auto& tri = m.triangle(t);
      const auto at = [&](int x) -> const Vec2& { return x == v ? p : P[x]; };
      sum += shape_energy(at(tri[0]), at(tri[1]), at(tri[2]));
    }
    return sum;
  };
  bool on_line = false;  // a boundary Steiner point, which moves along its boundary line
  Vec2 target = Vec2::Zero();
  if (m.is_boundary_vertex(v)) {
    const auto [before, after] = m.boundary_neighbours(v);
    target = 0.5 * (P[before] + P[after]);
    on_line = true;
  } else {
    double area = 0.0;
    for (const int t : ring) {
      const auto& [a, b, c] = m.triangle(t);
      const double w = orient2(P[a], P[b], P[c]);
      target += w * (P[a] + P[b] + P[c]) / 3.0;
      area += w;
    }
    if (!(area > 0.0)) return false;
    target /= area;
  }
  double shortest = HUGE_VAL;
  for (const int t : ring)
    for (const int x : m.triangle(t))
      if (x != v) shortest = std::min(shortest, (P[x] - P[v]).norm());
  Vec2 best = P[v];
  double best_e = energy(best);
  bool moved = false;
  const auto try_point = [&](const Vec2& p) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return false;
    const double e = energy(p);
    if (!(e < best_e * (1.0 - 1e-12))) return false;
    best = p;
    best_e = e;
    moved = true;
    return true;
  };
  for (const double step : {1.0, 0.5, 0.25})
    if (try_point(P[v] + step * (target - P[v]))) break;
  // Then descend the energy along its numerical gradient (inside only: the measure does not see
  // size, and a boundary point that followed it could creep into a sharp corner).
  if (!on_line) {
    follow_gradient(energy, try_point, best, -1.0, 3, 1e-6 * shortest, 0.5 * shortest,
                    1e-3 * shortest);
  }
  return moved && m.move_vertex(side, v, best);
}

// Mean length of the boundary edges between input vertices and Steiner points alike.
double mean_boundary_edge(const RefinementMesh& m, int side) {
  double sum = 0.0;
  int n = 0;
  for (int t = 0; t < m.num_triangles(); ++t) {
    const auto& tri = m.triangle(t);
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      if (m.edge_triangles(b, a)[0] < 0) {
        sum += length(m, side, a, b);
        ++n;
      }
    }
  }
  return n > 0 ? sum / n : 0.0;
}

// Distance from p to the closed polygon through `ring`.
double distance_to_boundary(const std::vector<Vec2>& ring, const Vec2& p) {
  double best = HUGE_VAL;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % ring.size()];
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + s * ab)).squaredNorm());
  }
  return std::sqrt(best);
}

// The sizing of both meshes: lengths relative to the graded targets (graded by the distance to
// the nearest loop, holes included), in the metric the two
// meshes share (the geometric mean of the relative lengths in each). Where one mesh needs more
// vertices than the other, both then compromise on size (shape is what the relaxation fixes);
// the larger of the two ratios gave as good angles with a quarter more Steiner points
// (scripts/eval-refine.sh).
class Sizing {
public:
  Sizing(const RefinementMesh& m, const std::array<double, 2>& base, double grading)
      : mesh_(m), base_(base), grading_(grading) {
    for (int side = 0; side < 2; ++side)
      for (const auto& loop : m.loops()) {  // the outer loop and each hole
        std::vector<Vec2>& ring = rings_[side].emplace_back();
        for (const int v : loop) ring.push_back(m.position(side, v));
      }
  }
  double relative_length(int a, int b) const {
    double r = 1.0;
    for (int side = 0; side < 2; ++side) {
      const Vec2 &p = mesh_.position(side, a), &q = mesh_.position(side, b);
      double inside = grading_ > 0.0 ? HUGE_VAL : 0.0;
      if (grading_ > 0.0)
        for (const auto& ring : rings_[side])
          inside = std::min(inside, distance_to_boundary(ring, 0.5 * (p + q)));
      const double target = base_[side] + grading_ * inside;
      r *= (p - q).norm() / target;
    }
    return std::sqrt(r);
  }

private:
  const RefinementMesh& mesh_;
  std::array<double, 2> base_;
  double grading_;
  std::vector<std::vector<Vec2>> rings_[2];
};

}  // namespace

CompatibleRemeshResult remesh_compatible(RefinementMesh& mesh, const CompatibleRemeshOptions& o) {
  CompatibleRemeshResult r;
  for (int side = 0; side < 2; ++side)
    r.edge_length[side] =
        o.edge_length[side] > 0.0 ? o.edge_length[side] : mean_boundary_edge(mesh, side);
  if (!(r.edge_length[0] > 0.0 && r.edge_length[1] > 0.0)) return r;

  const Sizing sizing(mesh, r.edge_length, o.grading);
  const auto not_long = [&sizing](int a, int b) {
    return sizing.relative_length(a, b) <= 4.0 / 3.0;
  };
  for (int round = 0; round < o.rounds; ++round) {
    // Splits, longest (relative to the targets) first, until no edge is too long.
    for (int pass = 0; pass < 8; ++pass) {
      std::vector<std::tuple<double, int, int>> edges;
      for (int t = 0; t < mesh.num_triangles(); ++t) {
        const auto& tri = mesh.triangle(t);
        for (int k = 0; k < 3; ++k) {
          const int a = tri[k], b = tri[(k + 1) % 3];
          const bool boundary = mesh.edge_triangles(b, a)[0] < 0;
          if ((a > b && !boundary) || (boundary && o.keep_boundary)) continue;
          const double ratio = sizing.relative_length(a, b);
          if (ratio > 4.0 / 3.0) edges.emplace_back(-ratio, std::min(a, b), std::max(a, b));
        }
      }
      if (edges.empty()) break;
      std::sort(edges.begin(), edges.end());
      int here = 0;
      for (const auto& [ratio, a, b] : edges) {
        if (mesh.num_vertices() >= o.max_vertices) break;
        const auto t = mesh.edge_triangles(a, b);
        if (t[0] < 0 && t[1] < 0) continue;  // split already, as part of a longer edge
        if (sizing.relative_length(a, b) <= 4.0 / 3.0) continue;
        const bool boundary = t[0] < 0 || t[1] < 0;
        if (mesh.split_edge(a, b) < 0) continue;
        ++here;
        r.boundary_splits += boundary;
      }
      r.splits += here;
      if (here == 0) break;
    }
    // Collapses of short interior Steiner edges.
    for (int v = mesh.num_vertices() - 1; v >= 0; --v) {
      if (v >= mesh.num_vertices() || mesh.is_boundary_vertex(v)) continue;
      for (const int u : mesh.neighbours(v)) {
        if (sizing.relative_length(v, u) < 0.8 && mesh.collapse_if(v, u, not_long) >= 0) {
          ++r.collapses;
          break;
        }
      }
    }
    r.flips += valence_flip_all(mesh);
    for (int sweep = 0; sweep < o.relax_sweeps; ++sweep)
      for (int v = 0; v < mesh.num_vertices(); ++v)
        for (int side = 0; side < 2; ++side) r.moves += relax_vertex(mesh, side, v);
  }
  return r;
}

}  // namespace morphkit
