// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "core/geometry/polygon.h"

namespace morphkit {

/// Checks that P is a simple polygon usable as a triangulation input.
/// @param[in] P     #P by 2 vertices of a closed polygon, either orientation.
/// @param[in] name  what to call the polygon in messages ("source", a file name, ...).
/// @throws InvalidInput with a one-line message `<name>: <problem>`, the first problem that
///   polygon_problem() finds (fewer than 3 vertices, a non-finite coordinate, a repeated vertex,
///   zero area, two intersecting edges); see there for the exact rules.
void validate_polygon(const Points2& P, const std::string& name);

}  // namespace morphkit
