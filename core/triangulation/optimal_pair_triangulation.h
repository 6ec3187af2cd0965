// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/triangulation/polygon_visibility.h"

namespace morphkit {

/// The Steiner-free compatible triangulation of two corresponding polygons that maximises the
/// smallest angle over both meshes, when one exists. Dynamic programming over the chords that are
/// diagonals of both polygons (every compatible triangulation without Steiner points uses only
/// those), O(n^3) time and O(n^2) memory.
/// @param[in] p, q    #n counter-clockwise polygons, vertex i corresponds to vertex i
/// @param[in] vp, vq  their visibility structures
/// @return counter-clockwise triangles over 0..n-1, or nothing if no such triangulation exists.
std::optional<std::vector<std::array<int, 3>>> optimal_pair_triangulation(
    const std::vector<Vec2>& p, const std::vector<Vec2>& q, const PolygonVisibility& vp,
    const PolygonVisibility& vq);

}  // namespace morphkit
