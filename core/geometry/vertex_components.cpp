// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/vertex_components.h"

#include <numeric>
#include <string>

#include "core/errors.h"

namespace morphkit {
namespace {

int root(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

}  // namespace

std::vector<int> vertex_components(const Triangles& F, int nv, int* count) {
  std::vector<int> parent(static_cast<std::size_t>(nv));
  std::iota(parent.begin(), parent.end(), 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (F(f, k) < 0 || F(f, k) >= nv) {
        throw InvalidInput("vertex_components: triangle " + std::to_string(f) +
                           " has a vertex index out of range");
      }
    }
    for (int k = 1; k < 3; ++k) {
      const int a = root(parent, F(f, 0)), b = root(parent, F(f, k));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the root is the smallest vertex
    }
  }
  std::vector<int> id(static_cast<std::size_t>(nv), -1);
  int n = 0;
  for (int v = 0; v < nv; ++v) {
    const int r = root(parent, v);
    if (id[r] < 0) id[r] = n++;
    id[v] = id[r];
  }
  if (count) *count = n;
  return id;
}

}  // namespace morphkit
