// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Untangling of a deformed triangle mesh whose triangles fold (self-occlusion morphing: where
/// the rigid handles on the two sides of a crease overlap, ARAP folds the blend band).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/geometry/vec2.h"

namespace morphkit {

struct UntangleOptions {
  int rounds = 8;       ///< untangling rounds at most (0: nothing runs)
  int iterations = 10;  ///< weighted ARAP iterations per round (0: only the kernel moves)
};

struct UntangleResult {
  int rounds = 0;  ///< rounds run (0: nothing was inverted, or rounds = 0)
  /// #V, 1 for the vertices that the kept state released (moved or free to move); every other
  /// vertex is exactly where it was.
  std::vector<char> released;
};

/// Untangles deformations of one rest mesh; the per-triangle rest data is prepared once.
/// For up to options.rounds rounds, each starting from the state with the fewest inverted
/// triangles so far: the vertices within k rings (round k) of every triangle inverted so far are
/// released, everything else staying fixed where it is; the inverted triangles' weights are
/// raised x8 and the released region is re-solved by weighted per-triangle ARAP (energy
/// sum_f w_f A_f |J_f - R_f|^2, factorised per round; a folded triangle's R_f is the rotation by
/// its fold_angle), kept only if it reduces the inverted count; then Gauss-Seidel sweeps move each
/// released vertex with an inverted incident triangle the least distance that brings every
/// incident triangle to a positive height (0.2 of its rest height, or less if its one-ring kernel
/// is too small), or, with an empty kernel, to the point maximising the smallest relative height
/// (optimisation-based untangling), within 1.5 of its shortest incident rest edge of where the
/// round found it. It stops at the first round that leaves no inverted triangle.
class Untangler {
public:
  /// @param rest  #V by 2 rest vertices; F  #F by 3 triangles, each counter-clockwise in rest.
  /// @throws InvalidInput if F is empty, an index is out of range or a rest triangle is not
  ///   counter-clockwise.
  Untangler(Points2 rest, Triangles F);

  /// @param V  #V by 2 deformed vertices, replaced by the kept state (the one with the fewest
  ///   inverted triangles, V itself if no round improved on it).
  /// @param fold_angle  #F rotation (radians) a triangle takes while it is folded in the ARAP step.
  /// @throws InvalidInput on a size mismatch or negative options; SolverError if a factorisation
  ///   or solve fails.
  UntangleResult untangle(Points2& V, const Eigen::VectorXd& fold_angle,
                          const UntangleOptions& options = {}) const;

private:
  bool kernel_move(Points2& V, int v, const Vec2& centre, double box) const;
  bool inverted(const Points2& V, Eigen::Index f) const;

  Points2 rest_;
  Triangles F_;
  // One-ring adjacency, incident triangles, per-triangle rest gradients (J_f = sum_k p_k g_k^T),
  // rest areas and the rest height of each corner over its opposite edge.
  std::vector<std::vector<int>> ring_, incident_;
  std::vector<Eigen::Matrix<double, 2, 3>> gradient_;
  std::vector<double> rest_area_;
  std::vector<std::array<double, 3>> rest_height_;
  std::vector<double> local_edge_;  // #V shortest rest length of the incident edges
};

}  // namespace morphkit
