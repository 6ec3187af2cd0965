// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/compatible_remesh.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <tuple>
#include <vector>

namespace morphkit {
namespace {

double length(const RefinementMesh& m, int side, int a, int b) {
  return (m.position(side, a) - m.position(side, b)).norm();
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

// The sizing of both meshes: lengths relative to the graded targets, in the metric the two
// meshes share (the geometric mean of the relative lengths in each). Where one mesh needs more
// vertices than the other, both then compromise on size (shape is what the relaxation fixes);
// the larger of the two ratios gave as good angles with a quarter more Steiner points
// (scripts/eval-refine.sh).
class Sizing {
public:
  Sizing(const RefinementMesh& m, const std::array<double, 2>& base, double grading)
      : mesh_(m), base_(base), grading_(grading) {
    for (int side = 0; side < 2; ++side)
      for (const int v : m.boundary()) ring_[side].push_back(m.position(side, v));
  }
  double relative_length(int a, int b) const {
    double r = 1.0;
    for (int side = 0; side < 2; ++side) {
      const Vec2 &p = mesh_.position(side, a), &q = mesh_.position(side, b);
      const double inside = grading_ > 0.0 ? distance_to_boundary(ring_[side], 0.5 * (p + q)) : 0.0;
      const double target = base_[side] + grading_ * inside;
      r *= (p - q).norm() / target;
    }
    return std::sqrt(r);
  }

private:
  const RefinementMesh& mesh_;
  std::array<double, 2> base_;
  double grading_;
  std::vector<Vec2> ring_[2];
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
        if (sizing.relative_length(v, u) < 0.8 &&
            mesh.collapse_short(v, u, not_long) >= 0) {
          ++r.collapses;
          break;
        }
      }
    }
    r.flips += mesh.valence_flip_all();
    for (int sweep = 0; sweep < o.relax_sweeps; ++sweep)
      for (int v = 0; v < mesh.num_vertices(); ++v)
        for (int side = 0; side < 2; ++side) r.moves += mesh.relax_vertex(side, v);
  }
  return r;
}

}  // namespace morphkit
