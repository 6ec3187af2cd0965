// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/remove_steiner_vertices.h"

#include <algorithm>
#include <array>
#include <map>
#include <vector>

#include "core/geometry/clearly_positive.h"
#include "core/geometry/triangle_min_angle.h"

namespace morphkit {
namespace {

using Triangle = std::array<int, 3>;

struct Editable {
  const std::vector<Points2>& shapes;
  std::vector<Triangle> triangles;
  std::vector<char> alive;
  std::vector<std::vector<int>> around;  // triangles of each vertex (dead ones included)

  // Smallest angle of triangle (a, b, c) in shape k, degrees.
  double angle(std::size_t k, int a, int b, int c) const {
    const Points2& V = shapes[k];
    return triangle_min_angle(V.row(a).transpose(), V.row(b).transpose(), V.row(c).transpose());
  }
  // Is (a, b, c) clearly positive in every shape, with no angle below floor[k] in shape k?
  bool acceptable(int a, int b, int c, const std::vector<double>& floor) const {
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      const Points2& V = shapes[k];
      const Vec2 A = V.row(a).transpose(), B = V.row(b).transpose(), C = V.row(c).transpose();
      if (!clearly_positive(A, B, C) || angle(k, a, b, c) < floor[k]) return false;
    }
    return true;
  }
  bool has_edge(int a, int b) const {
    for (const int t : around[static_cast<std::size_t>(a)]) {
      if (!alive[static_cast<std::size_t>(t)]) continue;
      const Triangle& f = triangles[static_cast<std::size_t>(t)];
      if (f[0] == b || f[1] == b || f[2] == b) return true;
    }
    return false;
  }
  void add(const Triangle& f) {
    const int t = static_cast<int>(triangles.size());
    triangles.push_back(f);
    alive.push_back(1);
    for (const int v : f) around[static_cast<std::size_t>(v)].push_back(t);
  }

  // Removes v if its link can be re-triangulated validly in every shape.
  bool remove(int v) {
    std::map<int, int> next;  // link edges a -> b of the triangles (v, a, b)
    std::vector<int> link_triangles;
    for (const int t : around[static_cast<std::size_t>(v)]) {
      if (!alive[static_cast<std::size_t>(t)]) continue;
      const Triangle& f = triangles[static_cast<std::size_t>(t)];
      const int k = f[0] == v ? 0 : f[1] == v ? 1 : 2;
      if (!next.insert({f[(k + 1) % 3], f[(k + 2) % 3]}).second) return false;
      link_triangles.push_back(t);
    }
    if (next.size() < 3) return false;
    std::vector<int> poly = {next.begin()->first};
    while (poly.size() <= next.size()) {
      const auto it = next.find(poly.back());
      if (it == next.end()) return false;
      if (it->second == poly[0]) break;
      poly.push_back(it->second);
    }
    if (poly.size() != next.size()) return false;
    // The new triangles may not have a smaller angle, in any shape, than the triangles they
    // replace.
    std::vector<double> floor(shapes.size(), 180.0);
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      for (const int t : link_triangles) {
        const Triangle& f = triangles[static_cast<std::size_t>(t)];
        floor[k] = std::min(floor[k], angle(k, f[0], f[1], f[2]));
      }
    }
    for (const int t : link_triangles) alive[static_cast<std::size_t>(t)] = 0;
    std::vector<Triangle> cut;
    while (poly.size() > 3) {
      const std::size_t m = poly.size();
      bool found = false;
      for (std::size_t i = 0; i < m && !found; ++i) {
        const int a = poly[(i + m - 1) % m], b = poly[i], c = poly[(i + 1) % m];
        if (!acceptable(a, b, c, floor) || has_edge(a, c)) continue;
        cut.push_back({a, b, c});
        add(cut.back());
        poly.erase(poly.begin() + static_cast<long>(i));
        found = true;
      }
      if (!found) break;
    }
    if (poly.size() == 3 && acceptable(poly[0], poly[1], poly[2], floor)) {
      add({poly[0], poly[1], poly[2]});
      return true;
    }
    // Undo: the ears cut so far go, the link triangles come back.
    for (std::size_t k = 0; k < cut.size(); ++k) alive[alive.size() - 1 - k] = 0;
    for (const int t : link_triangles) alive[static_cast<std::size_t>(t)] = 1;
    return false;
  }
};

}  // namespace

KeyframeMesh remove_steiner_vertices(const KeyframeMesh& mesh, int* removed) {
  const int nv = static_cast<int>(mesh.shapes[0].rows());
  Editable e{mesh.shapes, {}, {}, std::vector<std::vector<int>>(static_cast<std::size_t>(nv))};
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    e.add({mesh.triangles(f, 0), mesh.triangles(f, 1), mesh.triangles(f, 2)});
  }
  std::vector<char> keep(static_cast<std::size_t>(nv), 1);
  std::vector<char> on_loop(static_cast<std::size_t>(nv), 0);
  for (const int v : mesh.boundary) on_loop[static_cast<std::size_t>(v)] = 1;
  for (const auto& hole : mesh.holes) {
    for (const int v : hole) on_loop[static_cast<std::size_t>(v)] = 1;
  }
  int count = 0;
  for (int v = mesh.num_input_vertices; v < nv; ++v) {
    if (!on_loop[static_cast<std::size_t>(v)] && e.remove(v)) {
      keep[static_cast<std::size_t>(v)] = 0;
      ++count;
    }
  }
  if (removed) *removed = count;

  std::vector<int> index(static_cast<std::size_t>(nv), -1);
  int kept = 0;
  for (int v = 0; v < nv; ++v) {
    if (keep[static_cast<std::size_t>(v)]) index[static_cast<std::size_t>(v)] = kept++;
  }
  KeyframeMesh out;
  for (const Points2& V : mesh.shapes) {
    Points2 W(kept, 2);
    for (int v = 0; v < nv; ++v) {
      if (keep[static_cast<std::size_t>(v)]) W.row(index[static_cast<std::size_t>(v)]) = V.row(v);
    }
    out.shapes.push_back(std::move(W));
  }
  std::vector<Triangle> alive;
  for (std::size_t t = 0; t < e.triangles.size(); ++t) {
    if (e.alive[t]) alive.push_back(e.triangles[t]);
  }
  out.triangles.resize(static_cast<Eigen::Index>(alive.size()), 3);
  for (std::size_t t = 0; t < alive.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      out.triangles(static_cast<Eigen::Index>(t), k) =
          index[static_cast<std::size_t>(alive[t][static_cast<std::size_t>(k)])];
    }
  }
  const auto renumber = [&](const std::vector<int>& loop) {
    std::vector<int> r;
    for (const int v : loop) r.push_back(index[static_cast<std::size_t>(v)]);
    return r;
  };
  out.boundary = renumber(mesh.boundary);
  for (const auto& hole : mesh.holes) out.holes.push_back(renumber(hole));
  out.num_input_vertices = mesh.num_input_vertices;
  return out;
}

}  // namespace morphkit
