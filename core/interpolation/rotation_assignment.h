// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Consistent per-triangle rotation angles for rigid interpolation (thesis 4.2).
#include <Eigen/Core>
#include <optional>

#include "core/geometry/polygon.h"

namespace morphkit {

enum class RotationMethod {
  naive,      ///< atan2 of each rotation alone, in (-pi, pi]: inconsistent beyond pi
  propagate,  ///< depth-first unwrapping, each triangle against the one that reached it (Baxter
              ///< et al. 2008, Choi and Szymczak 2003), thin triangles included
  bfs,        ///< thesis 4.2.2: breadth first from a steady boundary triangle, thin ones isolated
};

/// Options of assign_rotations(); defaults are the arap-interp defaults.
struct RotationAssignmentOptions {
  RotationMethod method = RotationMethod::bfs;
  /// Triangle to start from; -1 (default) picks the boundary triangle with the smallest |beta|
  /// that is not thin (thesis 4.2.2: small rotations are steady). Used by propagate and bfs.
  int start_triangle = -1;
  /// Whole-shape turn in degrees: the start triangle gets the angle beta + 2 pi k closest to it,
  /// so a turn beyond 180 degrees (either way) is reachable. Unset (default): k = 0, i.e. the
  /// start triangle turns by less than half a turn, the shorter way. Ignored by naive.
  std::optional<double> turn_deg;
  /// bfs: a triangle whose smallest angle (in source or target) is below this, in degrees, is
  /// "long thin": its extracted angle is unreliable, so it never serves as a reference for its
  /// neighbours. Default 5.
  double thin_angle_deg = 5.0;
};

/// What assign_rotations() produced. Angles in radians, counter-clockwise positive.
struct RotationAssignment {
  Eigen::VectorXd angles;     ///< #F assigned angles, each beta_f + 2 pi k_f
  double total_rotation = 0;  ///< sum_f |angles_f|
  double largest_jump = 0;    ///< max |angles_f - angles_g| over triangles sharing an edge
  int changed = 0;            ///< triangles with k_f != 0
  int start_triangle = -1;    ///< the start actually used (-1 for naive)
};

/// Picks the multiple of 2 pi for each triangle's rotation angle (thesis 4.2.2, for bfs).
/// Triangles are neighbours when they share an edge. bfs: from the start triangle, breadth first,
/// a neighbour whose angle jumps by more than pi from the triangle that reached it is moved by the
/// nearest multiple of 2 pi. A thin triangle is wrapped the same way when reached (it keeps its
/// own angle modulo 2 pi, so a region turned beyond pi does not leave it turning the other way)
/// but is never enqueued, so its unreliable angle never propagates; a region reachable only through
/// thin triangles is entered through one, as a last resort. Disconnected parts restart at their own
/// smallest |beta|.
/// @param F          #F by 3 triangles (indices only; orientation is not used).
/// @param beta       #F naive angles in (-pi, pi] (radians).
/// @param min_angle  #F smallest corner angle of each triangle in degrees (over both meshes).
/// @throws InvalidInput if sizes differ, F is empty, or start_triangle is out of range.
RotationAssignment assign_rotations(const Triangles& F, const Eigen::VectorXd& beta,
                                    const Eigen::VectorXd& min_angle,
                                    const RotationAssignmentOptions& options = {});

}  // namespace morphkit
