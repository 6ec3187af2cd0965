// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <functional>

#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// Options of compatible_triangulation(); each default is the documented CLI default.
struct CompatibleTriangulationOptions {
  /// Upper bound on Steiner points added by link paths and leaf refinement; exceeding it throws
  /// SolverError (a guard against runaway recursion, far above what real inputs need).
  int max_steiner = 100000;
  /// Sub-polygon pairs with at most this many vertices are first given the Steiner-free compatible
  /// triangulation that maximises the smallest angle over both meshes, when one exists (exact
  /// O(n^3) dynamic programme; an addition to the thesis, which splits greedily by eq. 3.1 and so
  /// may need link paths where none are necessary). 0 runs the thesis's method alone.
  int optimal_max_vertices = 200;
  /// Optional progress callback, called with the fraction of the work in finished leaves, in
  /// (0, 1]: the whole pair has share 1, and each split divides its pair's share among the two
  /// children in proportion to their vertex count minus 2 (a pair of n vertices is worth the n - 2
  /// triangles it has without Steiner points). Strictly increasing: when a split is abandoned, the
  /// retry reports only fractions above the largest already reported. Called with exactly 1 once,
  /// by the last leaf, when the triangulation is complete (not at all if it fails first).
  std::function<void(double)> progress;
};

/// What compatible_triangulation() did, for reports.
struct CompatibleTriangulationStats {
  int common_diagonal_splits = 0;  ///< splits by a diagonal valid in both polygons (thesis eq. 3.1)
  int link_path_splits = 0;        ///< splits by a link path (thesis 3.2, eq. 3.2)
  int leaves = 0;                  ///< final sub-polygon pairs with one convex member
  int optimal_leaves = 0;  ///< final pairs solved without Steiner points by the dynamic programme
  int overlay_leaves = 0;  ///< final pairs no split could reduce, solved by the overlay fallback
  int link_path_steiner = 0;  ///< Steiner points on link paths
  int interior_steiner = 0;   ///< Steiner points inside leaves, placed by mean value coordinates
  /// Splits rolled back because a sub-polygon pair below them failed, with all they added (the
  /// counts above are those of the splits and leaves kept).
  int abandoned_splits = 0;

  /// Adds every count of s (the stats of several pieces or parts).
  CompatibleTriangulationStats& operator+=(const CompatibleTriangulationStats& s) {
    common_diagonal_splits += s.common_diagonal_splits;
    link_path_splits += s.link_path_splits;
    leaves += s.leaves;
    optimal_leaves += s.optimal_leaves;
    overlay_leaves += s.overlay_leaves;
    link_path_steiner += s.link_path_steiner;
    interior_steiner += s.interior_steiner;
    abandoned_splits += s.abandoned_splits;
    return *this;
  }
};

/// Compatible triangulation of two simple polygons with corresponding vertices (thesis ch. 3,
/// Algorithm 3.1): recursive split by the common valid diagonal maximising the smallest created
/// angle (eq. 3.1), link paths when none exists (eq. 3.2), constrained Delaunay triangulation of
/// the non-convex member of each final pair mapped onto the convex member with Floater's mean value
/// coordinates (eqs. 3.3-3.6).
/// @param[in] P  #N by 2 source polygon, simple, either orientation (see validate_polygon()).
/// @param[in] Q  #N by 2 target polygon; row i corresponds to row i of P; same orientation as P.
/// @return a mesh that passes check_compatible_mesh(); vertices 0..N-1 are P and Q's rows, every
///   triangle counter-clockwise, `boundary` = 0..N-1 in input order (for clockwise input that is
///   the reverse of the loop the counter-clockwise triangles run along).
/// @throws InvalidInput if P or Q is not a simple polygon, the counts differ, or the orientations
///   differ. @throws SolverError if the Steiner budget is exhausted or a linear solve fails.
/// Swapping P and Q yields the same triangles and Steiner points (with source/target swapped).
CompatibleMesh compatible_triangulation(const Points2& P, const Points2& Q,
                                        const CompatibleTriangulationOptions& options = {},
                                        CompatibleTriangulationStats* stats = nullptr);

}  // namespace morphkit
