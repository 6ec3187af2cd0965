// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <functional>
#include <string>

#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// Options of refine_compatible_mesh(); each default is the documented ct-refine default.
struct CompatibleRefinementOptions {
  /// Target smallest angle in degrees, per mesh capped by that mesh's corner limit (the smallest
  /// boundary corner angle, which bounds any triangulation's minimum angle) and by the pair's
  /// compatible corner limit (RefinementMesh::compatible_corner_limit(), which bounds the smaller
  /// minimum angle of any compatible pair with these boundaries). Default 20.
  double min_angle_deg = 20.0;
  /// Most Steiner points the refinement may add (on top of those already in the mesh). Default
  /// 5000.
  int max_steiner = 5000;
  /// Edges longer than this in either mesh (mesh units) are split first; 0 = no limit. Default 0.
  double max_edge = 0.0;
  /// Most refinement rounds (one insertion, then local flips and smoothing each), per run (the
  /// run after remeshing has its own). Default 5000.
  int max_iterations = 5000;
  /// Never split boundary edges (the boundary keeps exactly its vertices). Default false.
  bool keep_boundary = false;
  /// When the local operations alone miss the target, run again from a compatible isotropic
  /// remeshing (remesh_compatible()) of the input and keep the better of the two results.
  /// Default true.
  bool remesh = true;
  /// When the target is still missed, refine the best mesh again after midpoint subdivision
  /// (subdivide_compatible_mesh(): the same angles, four times the triangles), up to this many
  /// times while it raises the result and the Steiner budget allows; never under keep_boundary.
  /// Default 1.
  int subdivisions = 1;
  /// Finally remove the Steiner points that the result does without
  /// (coarsen_compatible_mesh(): each mesh keeps min(its target, its smallest angle) and
  /// max_edge). Default true.
  bool coarsen = true;
  /// Optional progress callback, fraction in [0, 1].
  std::function<void(double)> progress;
};

/// What refine_compatible_mesh() returns.
struct CompatibleRefinementResult {
  CompatibleMesh mesh;       ///< the refined mesh (valid, see the guarantees below)
  std::string stop_reason;   ///< "target met", "no operation improves", "iteration limit",
                             ///< or "Steiner limit"
  double target_angle[2]{};  ///< per mesh (source, target): min(min_angle_deg, corner limit,
                             ///< compatible corner limit), degrees
  double corner_limit[2]{};  ///< per mesh: smallest boundary corner angle, degrees
  double compatible_corner_limit = 0.0;  ///< of the pair, degrees (RefinementMesh)
  bool target_met = false;  ///< both meshes reach their target angle (and max_edge holds)
  bool remeshed = false;    ///< the result comes from the run that started with remeshing
  int subdivisions = 0;     ///< times the result's run started from a subdivided best mesh
  int flips = 0;            ///< edge flips applied
  int splits = 0;           ///< edge midpoints inserted (interior and boundary)
  int boundary_splits = 0;  ///< of which on boundary edges
  int insertions = 0;       ///< interior points inserted in a triangle (centroids)
  int collapses = 0;        ///< Steiner vertices removed by edge contraction during the rounds
  int coarsened = 0;        ///< Steiner vertices removed by the final coarsening
  int remaps = 0;           ///< whole-mesh re-placements by mean value coordinates kept
  int polishes = 0;         ///< joint moves of all free vertices (polish_angles()) kept
  int moves = 0;            ///< accepted smoothing moves (a vertex in one or both meshes)
  int iterations = 0;       ///< refinement rounds run
  // (The counts are those of the run that gave the result.)
};

/// Refines both meshes of a compatible pair together (thesis 3.4, after Surazhsky-Gotsman 2004):
/// edge flips that keep the quadrilateral strictly convex in both meshes and raise the smallest
/// angle over both; smoothing of interior vertices in each mesh (angle-based and area-based);
/// then rounds that split the longest edge on the longest-edge propagation path of the worst
/// triangle (relative to its mesh's target; midpoints in both meshes, boundary edges included
/// unless keep_boundary) or, for a boundary edge under keep_boundary, insert its centroid, or
/// remove one of its Steiner vertices by edge contraction when that raises the angles around it,
/// followed by local flips and smoothing. The best mesh seen (by the worse of the two meshes'
/// angle-to-target ratios, then their sum) is returned. If that misses the target and
/// `remesh` is set, the same runs again from remesh_compatible() of the input (a connectivity
/// made for both meshes at once), and the better result is returned (on a tie, the one with
/// fewer Steiner points). If the target is still missed, both runs start again from the better
/// result subdivided (subdivide_compatible_mesh()), up to `subdivisions` times, and that result
/// is kept while it is better, each mesh keeps its floor and, short of the target, it gains at
/// the rate the rounds must keep: a run stops ("no operation improves") once the last
/// max(50, input vertices) Steiner points raised the worse angle-to-target ratio by under 0.005
/// (both rules from a ratio of 0.5 on).
/// Every 20 rounds (every n / 50 rounds on a mesh of n > 1,000 vertices, so that these O(n)
/// passes cost a bounded amount per round) every vertex is smoothed (two sweeps) and every edge
/// flipped, and the mesh further below its target may also be re-placed whole by the mean
/// value coordinates of the other (thesis 3.3.2), kept only if valid and better. The free
/// vertices of a mesh below its target also move all at once
/// (RefinementSmoother::polish_interior()) at the start, every 20 rounds once the rounds stall,
/// and, when the target is missed, on the best mesh at the end, alternating with flips and
/// smoothing while that still raises it. Splits for max_edge come first and do not count as rounds
/// without a better mesh. Guarantees: the result passes check_compatible_mesh(); its smallest angle
/// over both meshes is at least the input's, and each mesh's is at least min(its input minimum, its
/// target); the vertices of the input keep their indices (input boundary vertices never move, the
/// others may); the run is deterministic.
/// @throws InvalidInput if `mesh` fails check_compatible_mesh() or an option is out of range
///   (min_angle_deg outside (0, 60), negative max_steiner, max_edge, max_iterations or
///   subdivisions).
CompatibleRefinementResult refine_compatible_mesh(const CompatibleMesh& mesh,
                                                  const CompatibleRefinementOptions& options = {});

}  // namespace morphkit
