// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "core/geometry/polygon.h"

namespace morphkit {

/// Relative height below which a triangle counts as numerically degenerate: see
/// degenerate_triangles().
inline constexpr double kDegenerateHeight = 1e-10;

/// The triangles of mesh (V, F) that are numerically degenerate: twice the signed area at most
/// kDegenerateHeight times (longest edge) times (diagonal of the bounding box of V), that is a
/// height over the longest edge at most 1e-10 of the mesh's size. Such a triangle is positive (or
/// negative) only in exact arithmetic: its orientation computed in doubles from coordinates of
/// the mesh's magnitude is within a few hundred thousand rounding errors of 0, so any consumer
/// that transforms it may see it flip. A mesh with fewer than one triangle gives an empty list.
/// @return the indices of those triangles, ascending.
/// @throws InvalidInput if an index of F is out of range.
std::vector<int> degenerate_triangles(const Points2& V, const Triangles& F);

}  // namespace morphkit
