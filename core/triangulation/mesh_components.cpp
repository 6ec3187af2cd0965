// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/mesh_components.h"

#include <cmath>

#include "core/errors.h"
#include "core/geometry/vertex_components.h"
#include "core/triangulation/mesh_loops.h"

namespace morphkit {
namespace {

double loop_area2(const Points2& V, const std::vector<int>& loop) {
  double a2 = 0.0;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    a2 += V(loop[j], 0) * V(loop[i], 1) - V(loop[i], 0) * V(loop[j], 1);
  }
  return std::abs(a2);
}

}  // namespace

std::vector<MeshComponent> mesh_components(const CompatibleMesh& mesh) {
  const int nv = static_cast<int>(mesh.target.rows());
  const std::vector<int> id = vertex_components(mesh.triangles, nv);
  const std::vector<std::vector<int>> loops = mesh_loops(mesh);
  std::vector<MeshComponent> out;
  std::vector<int> part_of_id(static_cast<std::size_t>(nv), -1);
  std::vector<std::vector<int>> members;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    if (loops[l].empty()) throw InvalidInput("mesh_components: empty loop");
    for (const int v : loops[l]) {
      if (v < 0 || v >= nv) throw InvalidInput("mesh_components: loop index out of range");
    }
    int& part = part_of_id[static_cast<std::size_t>(id[loops[l][0]])];
    if (part < 0) {
      part = static_cast<int>(members.size());
      members.emplace_back();
    }
    members[static_cast<std::size_t>(part)].push_back(static_cast<int>(l));
  }
  for (const std::vector<int>& m : members) {
    MeshComponent c;
    c.outer = m[0];
    for (const int l : m) {
      if (loop_area2(mesh.target, loops[l]) > loop_area2(mesh.target, loops[c.outer])) c.outer = l;
    }
    for (const int l : m) {
      if (l != c.outer) c.holes.push_back(l);
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace morphkit
