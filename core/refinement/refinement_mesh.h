// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// A compatible mesh pair open to the local operations of refinement (thesis 3.4, after
/// Surazhsky-Gotsman 2004): edge flips, edge splits, point insertion, vertex moves and edge
/// contraction, each applied to both meshes at once so that they keep one connectivity. Every
/// operation either keeps every triangle counter-clockwise with positive area in both meshes or
/// leaves the mesh unchanged, so a valid input stays valid (check_compatible_mesh()) after any
/// sequence of them. Angles are in degrees; `side` 0 is the source mesh, 1 the target mesh.
class RefinementMesh {
public:
  /// @throws InvalidInput with the problem of check_compatible_mesh() if `mesh` is not valid.
  explicit RefinementMesh(const CompatibleMesh& mesh);

  CompatibleMesh mesh() const;
  int num_vertices() const { return static_cast<int>(pos_[0].size()); }
  int num_triangles() const { return static_cast<int>(tris_.size()); }
  int num_steiner() const { return num_vertices() - num_input_; }
  const std::array<int, 3>& triangle(int t) const { return tris_[t]; }
  const Vec2& position(int side, int v) const { return pos_[side][v]; }
  bool is_boundary_vertex(int v) const { return on_boundary_[v] != 0; }
  /// The outer boundary loop (as CompatibleMesh::boundary).
  const std::vector<int>& boundary() const { return loops_[0]; }
  /// Every boundary loop: the outer loop, then each hole (as CompatibleMesh::holes). Hole loops
  /// are boundaries like the outer loop: their input vertices stay, their Steiner points move
  /// only along them, a split of one of their edges joins that loop, and mesh() returns them.
  const std::vector<std::vector<int>>& loops() const { return loops_; }
  /// Shortest spacing worth making in mesh `side`: 1e-4 times the mean length of its input
  /// boundary edges. Refinement splits no shorter edge and slides no boundary point closer to
  /// its neighbour: near a sharp corner, halving could otherwise go on until the angles there
  /// are known only to a few digits.
  double min_spacing(int side) const { return min_spacing_[side]; }

  /// Longest edge over both meshes (mesh units).
  double longest_edge() const;
  /// Smallest triangle angle of one mesh.
  double min_angle(int side) const;
  /// The three angles of triangle t in one mesh (at its vertices 0, 1, 2).
  std::array<double, 3> triangle_angles(int side, int t) const;
  /// Smallest angle of triangle t in one mesh.
  double triangle_min_angle(int side, int t) const;
  /// Corner limit of one mesh: the smallest interior angle over its boundary loops (holes
  /// included). Every triangulation that keeps the boundary vertices has a minimum angle at most
  /// this.
  double corner_limit(int side) const;
  /// Compatible corner limit: a bound on the smaller of the two meshes' minimum angles for every
  /// compatible triangulation that keeps the boundary vertices. At a boundary vertex with interior
  /// angles A (source) and B (target), both meshes have the same number k of triangles there,
  /// with k * 180 > max(A, B); in a mesh with angle X the smallest triangle corner at the vertex
  /// is at most X / k, and the triangle with the largest corner (at least X / k) has another
  /// angle at most (180 - X / k) / 2. So the vertex allows at most
  /// max over k of min(A / k, B / k, (180 - A / k) / 2, (180 - B / k) / 2), and the limit is the
  /// smallest of these over the boundary. It is at most min(corner_limit(0), corner_limit(1)).
  double compatible_corner_limit() const;

  /// Flips the interior edge a-b when the quadrilateral around it is strictly convex in both
  /// meshes and the sorted angles of its two triangles over both meshes improve lexicographically
  /// (the smallest first; angles_improve()). @return whether it flipped; false also when a-b is
  /// not an interior edge.
  bool try_flip(int a, int b);
  /// Flips the interior edge a-b when the quadrilateral a, d, b, c around it (triangles
  /// (a, b, c) and (b, a, d)) is strictly convex in both meshes and c-d is no edge yet, then
  /// calls adapt({a, b, c, d}), which may move those four vertices only (by move_vertex()), and
  /// keeps both when the sorted angles over both meshes of all triangles around the four improve
  /// (angles_improve()); otherwise the flip and the moves are undone exactly. Finds flips that
  /// pay off only once the vertices adapt. @return whether it kept them.
  bool try_flip_adapting(int a, int b, const std::function<void(const std::array<int, 4>&)>& adapt);
  /// Flips the interior edge a-b unconditionally when the flip is possible (as
  /// try_flip_adapting(): convex in both meshes, c-d no edge yet). @return whether it flipped.
  bool flip(int a, int b);
  /// The flip of interior edge a-b: triangles t1 = (a, b, c) and t2 = (b, a, d), when flip()
  /// would flip it (c-d is not an edge yet and the quadrilateral a, d, b, c is strictly convex,
  /// clearly_positive(), in both meshes); nothing otherwise.
  struct FlipQuad {
    int t1, t2, c, d;
  };
  std::optional<FlipQuad> flip_quad(int a, int b) const;
  /// try_flip() on every interior edge until none flips (edges re-checked around each flip).
  /// @return the number of flips.
  int flip_all();
  /// try_flip() on the given edges (pairs of vertices; the last first), pushing the four outer
  /// edges of each flipped quadrilateral, until none is left. @return the number of flips.
  int flip_edges(std::vector<std::array<int, 2>> edges);
  /// Inserts the midpoint of edge a-b in both meshes (a boundary edge too: the new vertex joins
  /// the loop of a and b, the outer loop or a hole, between them). @return the new vertex, or -1
  /// (mesh unchanged) when rounding would give a half of a sliver a non-positive area. @throws
  /// InvalidInput if a-b is no edge.
  int split_edge(int a, int b);
  /// Inserts a vertex inside triangle t at the same barycentric coordinates (all > 0, sum 1) in
  /// both meshes: a point's mean value coordinates with respect to the triangle around it are its
  /// barycentric coordinates (thesis 3.3.2), and they keep it inside the corresponding triangle.
  /// @return the new vertex, or -1 (mesh unchanged) when rounding would put it on an edge.
  int insert_in_triangle(int t, const std::array<double, 3>& barycentric);
  /// Moves vertex v of mesh `side` to p when every triangle around it stays clearly positive
  /// there (clearly_positive()); the caller keeps boundary points on the boundary (input
  /// boundary vertices are refused). @return whether it moved.
  bool move_vertex(int side, int v, const Vec2& p);
  /// Takes `positions` (#vertices) for mesh `side` when every triangle is clearly positive with
  /// them and every input boundary vertex keeps its place. @return whether it did.
  bool set_positions(int side, std::vector<Vec2> positions);
  /// Removes the interior Steiner vertex v (index >= num_input_vertices, not on the boundary) by
  /// contracting edge v-u onto u in both meshes, when the result is a valid disk (u and v share
  /// exactly the two neighbours across the edge), every changed triangle stays positive in both
  /// meshes, and the smallest angle over both meshes of the triangles around u and v rises.
  /// The last vertex then takes index v (so indices stay 0..n-1; input vertices keep theirs).
  /// @return the index of u after the removal, or -1 (mesh unchanged).
  int try_collapse(int v, int u);
  /// Removes the Steiner vertex v by contracting edge v-u onto u in both meshes when the result
  /// is valid (the link condition as in try_collapse(), every changed triangle positive) and every
  /// changed triangle keeps all its angles at least floor[side] in mesh `side`. A boundary Steiner
  /// point may go too, onto a boundary neighbour u (it lies on the straight input edge between
  /// its boundary neighbours, so the boundary keeps its shape). With max_edge > 0, also every
  /// new edge must be at most that long in both meshes. Coarsening once a target holds.
  /// @return as try_collapse().
  int try_collapse_keeping(int v, int u, const std::array<double, 2>& floor, double max_edge = 0.0);
  /// Contracts the interior Steiner edge v-u onto u like try_collapse() (same link condition,
  /// every changed triangle positive in both meshes) but instead of the angle condition requires
  /// edge_ok(u, w) for every neighbour w of v (the edges u-w afterwards, e.g. not too long).
  /// @return as try_collapse().
  int collapse_if(int v, int u, const std::function<bool(int, int)>& edge_ok);
  /// Neighbours of v (each once, ascending).
  std::vector<int> neighbours(int v) const;
  /// Triangles with directed edge a->b and b->a (-1 where there is none).
  std::array<int, 2> edge_triangles(int a, int b) const;
  /// Triangles around vertex v (indices into triangle()).
  const std::vector<int>& vertex_triangles(int v) const { return vertex_tris_[v]; }
  /// All triangles (counter-clockwise in both meshes) and all positions of one mesh.
  const std::vector<std::array<int, 3>>& triangles() const { return tris_; }
  const std::vector<Vec2>& positions(int side) const { return pos_[side]; }
  int num_input_vertices() const { return num_input_; }
  /// The boundary vertices before and after boundary vertex v along its loop (loops()).
  std::array<int, 2> boundary_neighbours(int v) const;
  /// Interior angle of the boundary polygon at boundary vertex v in one mesh, degrees: the sum
  /// of the triangle corners at v.
  double interior_angle(int side, int v) const;

private:
  void replace_triangle(int t, const std::array<int, 3>& tri);
  void remove_triangle(int t);
  int add_triangle(const std::array<int, 3>& tri);
  int add_vertex(const Vec2& s, const Vec2& t);
  /// try_collapse() with edge_ok and floor nullptr, collapse_if() with edge_ok,
  /// try_collapse_keeping() with floor.
  int collapse(int v, int u, const std::function<bool(int, int)>* edge_ok,
               const std::array<double, 2>* floor);
  /// The vertex of triangle t that is neither a nor b.
  int third_vertex(int t, int a, int b) const;
  /// Index into loops_ of the loop holding boundary vertex v.
  int loop_of(int v) const;

  std::vector<Vec2> pos_[2];
  std::vector<std::array<int, 3>> tris_;
  std::vector<std::vector<int>> vertex_tris_;  // triangles around each vertex
  std::vector<char> on_boundary_;
  std::vector<std::vector<int>> loops_;  // loops_[0] the outer loop, then the holes
  int num_input_ = 0;
  double min_spacing_[2] = {0.0, 0.0};
};

}  // namespace morphkit
