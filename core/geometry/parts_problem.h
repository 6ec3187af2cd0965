// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/polygon_with_holes.h"

namespace morphkit {

/// Why `parts` is not a valid shape of several parts, or nullopt if it is: each part is a valid
/// polygon with holes (polygon_with_holes_problem(), message prefixed "part k: "), no loops of
/// two parts cross or touch ("parts j and k cross at (x, y)" / "... touch at ..."), and no part
/// overlaps another: a part inside another's outer loop must lie inside one of its holes ("part
/// k overlaps part j"). One part: exactly polygon_with_holes_problem(), unprefixed.
/// Exact predicates. O(pairs of parts times their vertex counts' product).
std::optional<std::string> parts_problem(const std::vector<PolygonWithHoles>& parts);

}  // namespace morphkit
