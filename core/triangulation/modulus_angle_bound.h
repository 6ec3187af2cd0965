// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>

#include "core/triangulation/compatible_mesh.h"

namespace morphkit {

/// What modulus_angle_bound() proves about a pair of boundary polygons.
struct ModulusAngleBound {
  /// Lower bound on K, the largest ratio of singular values over the triangles' affine maps
  /// from one mesh to the other, for every compatible mesh of the two polygons (1: no bound).
  double distortion = 1.0;
  /// The input vertices a < b < c < d whose quadrilateral gives it (-1 when distortion is 1).
  std::array<int, 4> vertices{{-1, -1, -1, -1}};
  /// No compatible mesh has all its angles, in both meshes, at or above this (degrees, a
  /// multiple of 0.5; 60 when the bound does not restrict the pair).
  double angle_deg = 60.0;
};

/// The modulus bound on the smallest angle of any compatible mesh of a polygon pair (input
/// vertex i onto input vertex i; boundary Steiner points free to move along their edges).
/// A compatible mesh defines a piecewise-linear homeomorphism between the polygons; if all
/// angles in both meshes are at least theta, each triangle's map stretches by at most
/// K(theta), the largest singular-value ratio of an affine map between two triangles with all
/// angles >= theta (over a grid of angle triples that contains the extreme shapes), so the map
/// is K(theta)-quasiconformal and changes the modulus of every quadrilateral (the polygon with
/// four marked input vertices) by at most that factor. The modulus M(a, b, c, d), the
/// conductance between the boundary arcs a..b and c..d with the other two insulated, is
/// bracketed by piecewise-linear finite elements on each of the two meshes (which serve only as
/// discretisations; any valid mesh gives a valid bound, a finer one a tighter bound): the
/// discrete conductance is at least M, the conjugate one (arcs b..c and d..a) at least 1 / M.
/// So K >= M_source / M_target and its reciprocal, with M_source taken from below and M_target
/// from above, over all four input vertices. Cost: C(N, 4) quadrilaterals, each four dense
/// solves the size of the boundary.
/// Simply-connected only: the quadrilateral moduli above are those of a disk.
/// @param[in] mesh  a valid compatible mesh (check_compatible_mesh()) with N <= 32 input vertices
/// @throws InvalidInput if the mesh has holes, N > 32, the counts differ or an index is out of
///   range.
ModulusAngleBound modulus_angle_bound(const CompatibleMesh& mesh);

}  // namespace morphkit
