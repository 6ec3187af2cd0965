// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/refinement/subdivide_compatible_mesh.h"

#include <algorithm>
#include <map>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/triangulation/mesh_loops.h"

namespace morphkit {

CompatibleMesh subdivide_compatible_mesh(const CompatibleMesh& mesh) {
  const long n = mesh.source.rows();
  if (mesh.target.rows() != n) throw InvalidInput("source and target differ in vertex count");
  const long f = mesh.triangles.rows();
  auto in_range = [n](long v) { return v >= 0 && v < n; };
  for (long t = 0; t < f; ++t) {
    for (int k = 0; k < 3; ++k) {
      if (!in_range(mesh.triangles(t, k))) throw InvalidInput("triangle index out of range");
    }
  }
  const std::vector<std::vector<int>> loops = mesh_loops(mesh);
  for (const auto& loop : loops)
    if (!std::all_of(loop.begin(), loop.end(), in_range))
      throw InvalidInput("boundary index out of range");

  // Midpoint index per edge (smaller vertex first), in order of first appearance.
  std::map<std::pair<int, int>, int> midpoint;
  std::vector<std::pair<int, int>> edges;
  auto middle = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto [it, added] = midpoint.emplace(key, static_cast<int>(n + edges.size()));
    if (added) edges.push_back(key);
    return it->second;
  };
  CompatibleMesh out;
  out.triangles.resize(4 * f, 3);
  for (long t = 0; t < f; ++t) {
    const int a = mesh.triangles(t, 0), b = mesh.triangles(t, 1), c = mesh.triangles(t, 2);
    const int ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
    out.triangles.row(4 * t) << a, ab, ca;
    out.triangles.row(4 * t + 1) << ab, b, bc;
    out.triangles.row(4 * t + 2) << ca, bc, c;
    out.triangles.row(4 * t + 3) << ab, bc, ca;
  }
  const long m = n + static_cast<long>(edges.size());
  for (Points2* p : {&out.source, &out.target}) p->resize(m, 2);
  out.source.topRows(n) = mesh.source;
  out.target.topRows(n) = mesh.target;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    out.source.row(n + e) = 0.5 * (mesh.source.row(a) + mesh.source.row(b));
    out.target.row(n + e) = 0.5 * (mesh.target.row(a) + mesh.target.row(b));
  }
  for (std::size_t l = 0; l < loops.size(); ++l) {  // the outer loop, then each hole
    std::vector<int>& split = l == 0 ? out.boundary : out.holes.emplace_back();
    const std::size_t nb = loops[l].size();
    for (std::size_t i = 0; i < nb; ++i) {
      const int a = loops[l][i], b = loops[l][(i + 1) % nb];
      const auto it = midpoint.find(std::minmax(a, b));
      if (it == midpoint.end()) throw InvalidInput("boundary edge is not an edge of a triangle");
      split.push_back(a);
      split.push_back(it->second);
    }
  }
  out.num_input_vertices = mesh.num_input_vertices;
  // Each triangle's layers go to its four children.
  const auto four = [](const auto& v) {
    std::decay_t<decltype(v)> w(4 * v.size());
    for (long t = 0; t < v.size(); ++t) w.segment(4 * t, 4).setConstant(v(t));
    return w;
  };
  out.layers = mesh.layers;
  if (mesh.layers.depth.size() > 0) out.layers.depth = four(mesh.layers.depth);
  if (mesh.layers.part.size() > 0) out.layers.part = four(mesh.layers.part);
  return out;
}

}  // namespace morphkit
