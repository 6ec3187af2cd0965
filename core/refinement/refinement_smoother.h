// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/refinement/refinement_mesh.h"

namespace morphkit {

/// Vertex smoothing and polishing of a RefinementMesh (thesis 3.4): moves that raise the angles
/// of one mesh of the pair at a time, never lowering a smallest angle, and combinations of them
/// with flips. Works on the mesh it is given (which must outlive it); angles in degrees, `side`
/// 0 the source mesh, 1 the target mesh. Every move keeps the mesh valid (RefinementMesh).
class RefinementSmoother {
public:
  explicit RefinementSmoother(RefinementMesh& mesh);

  /// Vertices whose incident angles in mesh `side` are all at least `degrees` skip the
  /// (costly) gradient step of smooth_vertex() there. Default 180: every vertex takes it.
  void set_goal(int side, double degrees) { goal_[side] = degrees; }
  /// Moves vertex v, in each mesh separately, to the best of an angle-based (Zhou-Shimada), an
  /// area-weighted and a Laplacian position (or part of the way), then up the numerical gradient
  /// of its smallest incident angle, keeping a move only when every incident triangle stays
  /// clearly positive and the sorted incident angles improve (angles_improve(): the smallest
  /// never drops). A boundary Steiner point (index >= num_input_vertices) slides along the
  /// straight boundary between its two boundary neighbours, no closer to either than
  /// min_spacing(); input boundary vertices never move. @return whether it moved.
  bool smooth_vertex(int v);
  /// smooth_vertex() over all vertices, up to `sweeps` times (fewer once nothing moves).
  /// @return the number of moves.
  int smooth_all(int sweeps = 3);
  /// RefinementMesh::try_flip_adapting() with two sweeps of smooth_vertex() over the
  /// quadrilateral's vertices (c, d, a, b): a flip that pays off once its vertices adapt.
  bool try_flip_and_smooth(int a, int b);
  /// Flips around and smooths the vertices within two rings of `v` (after an insertion), adding
  /// the flips and moves to *flips and *moves (either may be null).
  void improve_around(int v, int* flips, int* moves);
  /// Re-places every interior vertex of mesh 1 - from_side by the mean value coordinates it has
  /// in mesh from_side (thesis 3.3.2, eqs. 3.3-3.6; boundary vertices fixed), so that the second
  /// mesh copies the first's local shapes, and keeps it only if every triangle stays clearly
  /// positive and that mesh's smallest angle rises. @return whether it was kept.
  bool remap_interior(int from_side);
  /// Moves every interior vertex of mesh `side` at once by polish_angles() (goal `goal_deg`),
  /// each boundary Steiner point sliding along the input edge it lies on (input vertices fixed),
  /// and keeps the result only if every triangle stays clearly positive, no boundary point comes
  /// closer than min_spacing() to its neighbour, and that mesh's smallest angle rises.
  /// With `region` (vertex indices), only the free vertices in it move and only the triangles
  /// around them count (a local joint step, e.g. after a removal); the checks are the same.
  /// @return whether it was kept.
  bool polish_interior(int side, double goal_deg, const std::vector<int>* region = nullptr);

private:
  bool smooth_side(int side, int v);
  /// Takes `moved` as mesh `side`'s positions if every triangle stays clearly positive there
  /// and its smallest angle rises; with `changed`, the triangles holding every moved vertex,
  /// the smallest angle over those. @return whether it did.
  bool replace_if_better(int side, std::vector<Vec2> moved,
                         const std::vector<std::array<int, 3>>* changed = nullptr);

  RefinementMesh& mesh_;
  double goal_[2] = {180.0, 180.0};
};

}  // namespace morphkit
