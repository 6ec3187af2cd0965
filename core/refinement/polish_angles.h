// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <vector>

#include "core/geometry/vec2.h"

namespace morphkit {

/// Moves the movable vertices of one triangle mesh all at once to lift its small angles to
/// `goal_deg`: Levenberg-Marquardt least squares on the residuals max(0, goal - angle) of every
/// triangle corner (signed angles, so a folding triangle only raises them). Local smoothing moves
/// one vertex at a time and stalls where several small angles must rise together (a corner fan
/// to be split evenly, a row of thin triangles); a joint step lifts them at once.
/// Pure geometry: the caller decides whether to keep the result (it is not checked here).
/// @param[in] tris       triangles (vertex indices into pos), counter-clockwise
/// @param[in] pos        vertex positions
/// @param[in] movable    per vertex, whether it may move (#pos entries)
/// @param[in] goal_deg   angle in degrees, in (0, 60)
/// @param[in] iterations most Levenberg-Marquardt steps
/// @param[in] slide      empty, or per vertex (#pos entries) a direction along which a vertex
///                       that is not movable may slide (a boundary point on a straight edge;
///                       zero: it stays); the caller keeps it on its edge
/// @return the new positions (#pos; the vertices that may not move keep theirs exactly)
/// @throws InvalidInput on mismatched sizes, an index out of range or a goal outside (0, 60).
std::vector<Vec2> polish_angles(const std::vector<std::array<int, 3>>& tris,
                                const std::vector<Vec2>& pos, const std::vector<bool>& movable,
                                double goal_deg, int iterations = 60,
                                const std::vector<Vec2>& slide = {});

}  // namespace morphkit
