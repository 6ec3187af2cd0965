// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <optional>
#include <string>

#include "core/geometry/polygon_with_holes.h"

namespace morphkit {

/// Why `shape` is not a valid polygon with holes, or nullopt if it is. Checked in this order:
/// the outer loop is a simple polygon (polygon_problem(), message prefixed "outer loop: "); each
/// hole is ("hole k: ..."); no hole crosses or touches the outer loop ("hole k crosses the outer
/// loop at (x, y)" / "hole k touches the outer loop at (x, y)"); no two holes cross or touch
/// ("holes j and k cross at ..." / "... touch at ..."); every hole lies inside the outer loop
/// ("hole k is outside the outer loop"); no hole lies inside another ("hole k is inside hole j").
/// Crossing means two edges crossing properly; touching, any other common point.
/// Exact predicates (orient2d_sign()). O(sum over pairs of loops of their vertex counts' product),
/// pairs whose bounding boxes are disjoint skipped.
std::optional<std::string> polygon_with_holes_problem(const PolygonWithHoles& shape);

}  // namespace morphkit
