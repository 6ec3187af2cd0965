// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/check_compatible_mesh.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <locale>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/geometry/parts_problem.h"
#include "core/geometry/polygon_with_holes_problem.h"
#include "core/geometry/validate_polygon.h"
#include "core/geometry/vertex_components.h"
#include "core/triangulation/mesh_components.h"
#include "core/triangulation/mesh_loops.h"

namespace morphkit {
namespace {

using std::to_string;

MeshValidity fail(std::string problem) { return {false, std::move(problem)}; }

std::string edge_name(int a, int b) { return to_string(a) + "-" + to_string(b); }

std::string fmt(double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(6);
  s << v;
  return s.str();
}

// Twice the signed area of triangle f in V, in double precision.
double triangle_area2(const Points2& V, const Triangles& F, int f) {
  const auto a = V.row(F(f, 0));
  const auto b = V.row(F(f, 1));
  const auto c = V.row(F(f, 2));
  return (b(0) - a(0)) * (c(1) - a(1)) - (b(1) - a(1)) * (c(0) - a(0));
}

// Is `loop` equal to `ref` up to a cyclic rotation?
bool same_cycle(const std::vector<int>& loop, const std::vector<int>& ref) {
  if (loop.size() != ref.size()) return false;
  if (ref.empty()) return true;
  const auto start = std::find(loop.begin(), loop.end(), ref[0]);
  if (start == loop.end()) return false;
  const std::size_t s = static_cast<std::size_t>(start - loop.begin());
  for (std::size_t k = 0; k < ref.size(); ++k) {
    if (loop[(s + k) % loop.size()] != ref[k]) return false;
  }
  return true;
}

Points2 loop_positions(const Points2& V, const std::vector<int>& loop) {
  Points2 poly(static_cast<Eigen::Index>(loop.size()), 2);
  for (std::size_t k = 0; k < loop.size(); ++k)
    poly.row(static_cast<Eigen::Index>(k)) = V.row(loop[k]);
  return poly;
}

// The geometric check of a mesh of several parts: mesh.boundary an outer loop, every part a
// valid polygon with holes, the parts disjoint (parts_problem()).
MeshValidity parts_validity(const CompatibleMesh& mesh, int num_parts) {
  const std::vector<MeshComponent> parts = mesh_components(mesh);
  if (static_cast<int>(parts.size()) != num_parts) {
    return fail("the triangles form " + to_string(num_parts) + " parts, but only " +
                to_string(parts.size()) + " of them have a boundary loop");
  }
  if (parts[0].outer != 0) return fail("mesh.boundary is a hole of its part, not its outer loop");
  int next = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    bool in_order = parts[k].outer == next++;
    for (const int h : parts[k].holes) in_order = in_order && h == next++;
    if (!in_order) {
      return fail("the loops of part " + to_string(k) +
                  " are not consecutive in mesh.boundary, mesh.holes with its outer loop first");
    }
  }
  const std::vector<std::vector<int>> loops = mesh_loops(mesh);
  for (const Points2* V : {&mesh.source, &mesh.target}) {
    if (V == &mesh.source && mesh.layers.depth.size() != 0) continue;
    std::vector<PolygonWithHoles> shape;
    for (const MeshComponent& part : parts) {
      shape.push_back({loop_positions(*V, loops[static_cast<std::size_t>(part.outer)]), {}});
      for (const int h : part.holes) {
        shape.back().holes.push_back(loop_positions(*V, loops[static_cast<std::size_t>(h)]));
      }
    }
    if (const auto problem = parts_problem(shape)) {
      return fail(std::string(V == &mesh.source ? "source: " : "target: ") + *problem +
                  " (parts in the order of their first loop in mesh.boundary, mesh.holes)");
    }
  }
  return {};
}

}  // namespace

MeshValidity check_compatible_mesh(const CompatibleMesh& mesh) {
  const Points2& S = mesh.source;
  const Points2& T = mesh.target;
  const Triangles& F = mesh.triangles;
  const int nv = static_cast<int>(S.rows());
  const int nf = static_cast<int>(F.rows());
  const int n_in = mesh.num_input_vertices;

  if (S.rows() != T.rows()) {
    return fail("source has " + to_string(S.rows()) + " vertices but target has " +
                to_string(T.rows()));
  }
  if (n_in < 3 || n_in > nv) {
    return fail("num_input_vertices is " + to_string(n_in) + " (need 3.." + to_string(nv) + ")");
  }
  for (int i = 0; i < nv; ++i) {
    for (const Points2* V : {&S, &T}) {
      if (!std::isfinite((*V)(i, 0)) || !std::isfinite((*V)(i, 1))) {
        return fail(std::string(V == &S ? "source" : "target") + " vertex " + to_string(i) +
                    " has a non-finite coordinate");
      }
    }
  }
  if (nf == 0) return fail("mesh has no triangles");
  try {
    check_triangle_layers(mesh.layers, nf);
  } catch (const std::exception& e) {
    return fail(e.what());
  }

  std::vector<char> used(nv, 0);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      if (v < 0 || v >= nv) {
        return fail("triangle " + to_string(f) + " has vertex index " + to_string(v) +
                    " out of range [0, " + to_string(nv) + ")");
      }
      used[v] = 1;
    }
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2)) {
      return fail("triangle " + to_string(f) + " repeats a vertex (" + to_string(F(f, 0)) + ", " +
                  to_string(F(f, 1)) + ", " + to_string(F(f, 2)) + ")");
    }
  }
  for (int v = 0; v < nv; ++v) {
    if (!used[v]) return fail("vertex " + to_string(v) + " is not used by any triangle");
  }
  for (int f = 0; f < nf; ++f) {
    for (const Points2* V : {&S, &T}) {
      const double a2 = triangle_area2(*V, F, f);
      if (!(a2 > 0.0)) {
        return fail("triangle " + to_string(f) + " has non-positive signed area in " +
                    (V == &S ? "source" : "target") + " (2A = " + fmt(a2) + ")");
      }
    }
  }

  // Directed edges (from, to, triangle), sorted by undirected key so that uses of one edge group.
  std::vector<std::tuple<int, int, int, int, int>> uses;  // lo, hi, from, to, triangle
  uses.reserve(3 * static_cast<std::size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k);
      const int b = F(f, (k + 1) % 3);
      uses.emplace_back(std::min(a, b), std::max(a, b), a, b, f);
    }
  }
  std::sort(uses.begin(), uses.end());
  std::vector<int> boundary_next(nv, -1);
  int num_edges = 0;
  int num_boundary_edges = 0;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && std::get<0>(uses[j]) == std::get<0>(uses[i]) &&
           std::get<1>(uses[j]) == std::get<1>(uses[i])) {
      ++j;
    }
    const auto& [lo, hi, from, to, f0] = uses[i];
    ++num_edges;
    if (j - i > 2) {
      return fail("edge " + edge_name(lo, hi) + " is shared by " + to_string(j - i) +
                  " triangles (non-manifold)");
    }
    if (j - i == 2) {
      if (std::get<2>(uses[i + 1]) == from) {
        return fail("edge " + edge_name(from, to) + " is used in the same direction by triangles " +
                    to_string(f0) + " and " + to_string(std::get<4>(uses[i + 1])) +
                    " (duplicate or inconsistently oriented triangles)");
      }
    } else {
      if (boundary_next[from] != -1) {
        return fail("vertex " + to_string(from) +
                    " starts two boundary edges (the boundary is not one simple loop)");
      }
      boundary_next[from] = to;
      ++num_boundary_edges;
    }
    i = j;
  }

  // Every boundary loop of the triangles, each from its smallest vertex.
  std::vector<std::vector<int>> loops;
  std::vector<char> on_loop(nv, 0);
  for (int start = 0; start < nv; ++start) {
    if (boundary_next[start] == -1 || on_loop[start]) continue;
    std::vector<int> loop;
    for (int v = start;;) {
      loop.push_back(v);
      on_loop[v] = 1;
      v = boundary_next[v];
      if (v == start) break;
      if (v < 0 || on_loop[v] || static_cast<int>(loop.size()) > num_boundary_edges) {
        return fail("boundary edges do not close into a loop");
      }
    }
    loops.push_back(std::move(loop));
  }
  if (loops.empty()) return fail("mesh has no boundary edge (closed surface)");
  const int num_holes = static_cast<int>(mesh.holes.size());
  if (num_holes == 0 && loops.size() > 1) {
    return fail("boundary has more than one loop (" + to_string(loops[0].size()) + " of " +
                to_string(num_boundary_edges) +
                " boundary edges in the first): a hole or a "
                "disconnected piece");
  }
  if (static_cast<int>(loops.size()) != 1 + num_holes) {
    return fail("the triangles have " + to_string(loops.size()) +
                " boundary loops, but the mesh lists " + to_string(1 + num_holes) +
                " (the outer boundary and " + to_string(num_holes) + " holes)");
  }
  int num_parts = 1;
  vertex_components(F, nv, &num_parts);
  const int euler = nv - num_edges + nf;
  // Each part, a disk with h_k holes, contributes 1 - h_k; the loops are the parts plus the holes.
  const int expected_euler = 2 * num_parts - (1 + num_holes);
  if (euler != expected_euler) {
    return fail("Euler characteristic V - E + F = " + to_string(nv) + " - " + to_string(num_edges) +
                " + " + to_string(nf) + " = " + to_string(euler) +
                (num_parts > 1 ? " (" + to_string(num_parts) + " parts with " +
                                     to_string(1 + num_holes - num_parts) + " holes in all have " +
                                     to_string(expected_euler) + ")"
                 : num_holes == 0 ? std::string(" (a disk has 1)")
                                  : " (a disk with " + to_string(num_holes) + " holes has " +
                                        to_string(1 - num_holes) + ")"));
  }

  // mesh.boundary and each hole are in input order: for the outer loop the counter-clockwise loop
  // for counter-clockwise input, its reverse for clockwise input. Either way the input vertices
  // must increase along it: 0..N0-1 on the boundary, then each hole the next range.
  std::vector<char> matched(loops.size(), 0);
  int expected = 0;
  for (int k = -1; k < num_holes; ++k) {
    const std::vector<int>& ref = k < 0 ? mesh.boundary : mesh.holes[static_cast<std::size_t>(k)];
    const std::string what = k < 0 ? "mesh.boundary" : "mesh.holes[" + to_string(k) + "]";
    bool found = false;
    for (std::size_t l = 0; l < loops.size() && !found; ++l) {
      if (matched[l]) continue;
      const std::vector<int> reversed(loops[l].rbegin(), loops[l].rend());
      found = same_cycle(loops[l], ref) || same_cycle(reversed, ref);
      if (found) matched[l] = 1;
    }
    if (!found && k < 0 && num_holes == 0) {
      return fail("mesh.boundary (" + to_string(ref.size()) +
                  " vertices) is not the boundary loop of the triangles (" +
                  to_string(loops[0].size()) + " vertices), in either direction");
    }
    if (!found) {
      return fail(what + " (" + to_string(ref.size()) +
                  " vertices) is not a boundary loop of the triangles, in either direction");
    }
    const auto first = std::find(ref.begin(), ref.end(), expected);
    if (first == ref.end()) {
      return fail(k < 0 ? std::string("input vertex 0 is not on the boundary")
                        : "input vertex " + to_string(expected) + " is not on " + what +
                              " (each loop holds the next range of input vertices)");
    }
    std::vector<int> inputs;  // input vertices along ref, from `expected`
    for (std::size_t j = 0; j < ref.size(); ++j) {
      const int v = ref[(static_cast<std::size_t>(first - ref.begin()) + j) % ref.size()];
      if (v < n_in) inputs.push_back(v);
    }
    const int m = static_cast<int>(inputs.size());
    bool decreasing = m >= 3;
    for (int j = 1; j < m && decreasing; ++j) decreasing = inputs[j] == expected + m - j;
    if (decreasing) {
      return fail(what +
                  " lists the input vertices in decreasing order; it must keep input "
                  "order (for clockwise input: the reverse of the triangles' counter-clockwise "
                  "loop)");
    }
    for (const int v : inputs) {
      if (v != expected) {
        return fail("input vertex " + to_string(v) + " found on " +
                    (k < 0 ? std::string("the boundary") : what) + " where input vertex " +
                    to_string(expected) + " was expected (input vertices must be in order)");
      }
      ++expected;
    }
  }
  if (expected != n_in) {
    return fail("input vertex " + to_string(expected) + " is not on the boundary");
  }

  // Positive triangles plus simple, disjoint, properly nested loops make each mesh an embedding of
  // the disk with holes. A layered source (a posed body) is only locally injective: its parts may
  // overlap, drawn by depth.
  if (num_parts > 1) return parts_validity(mesh, num_parts);
  for (const Points2* V : {&S, &T}) {
    if (V == &S && mesh.layers.depth.size() != 0) continue;
    const std::vector<int>& ref = mesh.boundary;
    const auto zero = std::find(ref.begin(), ref.end(), 0);
    std::vector<int> from_zero(zero, ref.end());
    from_zero.insert(from_zero.end(), ref.begin(), zero);
    try {
      validate_polygon(loop_positions(*V, from_zero), "boundary");
    } catch (const std::exception& e) {
      return fail(std::string(V == &S ? "source " : "target ") + e.what() +
                  " (indices are positions along mesh.boundary from vertex 0)");
    }
    if (num_holes == 0) continue;
    PolygonWithHoles shape{loop_positions(*V, ref), {}};
    for (const std::vector<int>& hole : mesh.holes) shape.holes.push_back(loop_positions(*V, hole));
    if (const auto problem = polygon_with_holes_problem(shape)) {
      return fail(std::string(V == &S ? "source: " : "target: ") + *problem +
                  " (vertex indices are positions along mesh.boundary and mesh.holes)");
    }
  }
  return {};
}

}  // namespace morphkit
